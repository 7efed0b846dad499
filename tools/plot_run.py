#!/usr/bin/python3
"""Plots of one edflow-vp run, as PNG (Debian's python3-matplotlib).

  tools/plot_run.py --report r.json [--series s.csv] [--vcd k.vcd] [--power-timeline p.csv] --out DIR
  tools/plot_run.py ... --html DIR     # the plots and the report's tables as DIR/index.html

From the report: service-II histograms per PE (by kind of item) and latency
CDFs through the reported quantiles (sensor to result; accept to the last
column of a streamed result). From
--series (run --series): FIFO occupancy over time. From --vcd (run --vcd
--vcd-signals '*threshold.value' --vcd-signals '*delta_ts.value'): the area
threshold k, the feedback threshold and the slice duration over time (the
status registers the PEs publish at each rotation). Power over time and per
module (tools/plot_power.py): from the report (run --series S --power, or
--power) or a run --power-timeline CSV. --html: one self-contained page
(tools/run_page.py).
"""
import argparse
import csv
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from plot_power import power_plots  # noqa: E402
from run_page import write_page  # noqa: E402


def short(name):
    return name.replace("top.edflow.", "").replace("top.", "")


def service_histograms(report, out):
    pes = [(n, p) for n, p in report["pes"].items() if p.get("service_cycles", {}).get("by_kind")]
    pes.sort(key=lambda np_: -np_[1]["service_cycles"]["utilisation"])
    pes = pes[:12]
    cols = 4
    rows = (len(pes) + cols - 1) // cols
    fig, axes = plt.subplots(rows, cols, figsize=(4 * cols, 2.6 * rows), squeeze=False)
    for ax, (name, pe) in zip(axes.flat, pes):
        for kind, d in pe["service_cycles"]["by_kind"].items():
            h = d.get("histogram", [])
            if h:
                ax.bar([v for v, _ in h], [n for _, n in h], width=2, label=kind, alpha=0.7)
        ax.set_yscale("log")
        ax.set_title(f"{short(name)}\nutilisation {100 * pe['service_cycles']['utilisation']:.1f} %", fontsize=8)
        ax.set_xlabel("service II, cycles", fontsize=7)
        ax.tick_params(labelsize=7)
        ax.legend(fontsize=6)
    for ax in list(axes.flat)[len(pes):]:
        ax.axis("off")
    b = report.get("bottleneck", {})
    fig.suptitle(f"Service II per item by kind (bounding PE: {short(b.get('pe', '?'))})", fontsize=10)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "service_ii.png"), dpi=80)
    plt.close(fig)


def quantile_cdf(ax, d, label):
    """A CDF through a distribution's quantiles (the report keeps min, p50, p95, p99, max)."""
    if not d or not d.get("count"):
        return
    xs = [d["min"], d["p50"], d["p95"], d["p99"], d["max"]]
    ax.plot(xs, [0, 0.5, 0.95, 0.99, 1.0], marker="o", label=label)


def latency_cdfs(report, out):
    fig, ax = plt.subplots(figsize=(7, 4))
    stats = report["stats"]
    quantile_cdf(ax, stats.get("top.output_packer", {}).get("flow_latency"), "sensor to result (output packer)")
    for name in ["top.edflow.abmof.s1.reorder_stream", "top.edflow.abmof.s1.col_sad", "top.edflow.abmof.s0.col_sad"]:
        quantile_cdf(ax, stats.get(name, {}).get("latency_stream_end"), short(name) + " to its last column")
    ax.set_xscale("log")
    ax.set_xlabel("latency, cycles")
    ax.set_ylabel("share of items (matched items for the PEs)")
    ax.legend(fontsize=7)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "latency_cdf.png"), dpi=80)
    plt.close(fig)


def fifo_occupancy(series_csv, report, out):
    by_fifo = {}
    with open(series_csv) as f:
        for row in csv.DictReader(f):
            if row["block"] in report["fifos"] and row["series"] in ("occupancy_max", "occupancy_mean"):
                by_fifo.setdefault(row["block"], {}).setdefault(row["series"], []).append(
                    (float(row["t_start_us"]) / 1e3, float(row["value"])))
    # The FIFOs that came closest to full.
    ranked = sorted(by_fifo, key=lambda p: -report["fifos"][p]["occupancy"]["max"] / report["fifos"][p]["depth"])[:6]
    fig, axes = plt.subplots(len(ranked), 1, figsize=(8, 1.5 * len(ranked) + 0.5), sharex=True, squeeze=False)
    for ax, path in zip(axes.flat, ranked):
        for series, style in (("occupancy_max", "-"), ("occupancy_mean", "--")):
            pts = by_fifo[path].get(series, [])
            ax.plot([t for t, _ in pts], [v for _, v in pts], style, drawstyle="steps-post", label=series[10:])
        ax.axhline(report["fifos"][path]["depth"], color="red", linewidth=0.8)
        ax.set_ylabel("items", fontsize=7)
        ax.set_title(f"{short(path)} (depth {report['fifos'][path]['depth']})", fontsize=8)
        ax.tick_params(labelsize=7)
        ax.legend(fontsize=6, loc="upper right")
    axes.flat[-1].set_xlabel("simulated time, ms")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "fifo_occupancy.png"), dpi=80)
    plt.close(fig)


def read_vcd(path):
    """{hierarchical name: [(t_ps, value)]} of a VCD written by edflow-vp."""
    names, scope, series, t = {}, [], {}, 0
    with open(path) as f:
        for line in f:
            w = line.split()
            if not w:
                continue
            if w[0] == "$scope":
                scope.append(w[2])
            elif w[0] == "$upscope":
                scope.pop()
            elif w[0] == "$var":
                names[w[3]] = ".".join(scope + [w[4]])
            elif w[0].startswith("#"):
                t = int(w[0][1:])
            elif w[0].startswith("b") and "x" not in w[0] and len(w) == 2 and w[1] in names:
                series.setdefault(names[w[1]], []).append((t, int(w[0][1:], 2)))
    return series


def k_and_slices(vcd, out):
    series = read_vcd(vcd)
    wanted = [n for n in sorted(series) if n.startswith("abmof.") and
              n.endswith(("area_threshold.value", "feedback_threshold.value", "delta_ts.value"))]
    if not wanted:
        return
    fig, axes = plt.subplots(len(wanted), 1, figsize=(8, 1.8 * len(wanted) + 0.5), sharex=True, squeeze=False)
    for ax, name in zip(axes.flat, wanted):
        pts = series[name]
        slices = name.endswith("delta_ts.value")
        # delta-ts is the last slice's duration >> 9 (in units of 512 us)
        ax.plot([t / 1e9 for t, _ in pts], [v * 0.512 if slices else v for _, v in pts],
                drawstyle="steps-post", marker=".")
        ax.set_ylabel("ms" if slices else "events", fontsize=7)
        ax.set_title("slice duration (delta-ts x 512 us)" if slices else name[:-6] + " (k)", fontsize=8)
        ax.tick_params(labelsize=7)
    axes.flat[-1].set_xlabel("simulated time, ms")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "k_and_slice_duration.png"), dpi=80)
    plt.close(fig)


TITLES = {"fifo_occupancy.png": "FIFO occupancy over time", "service_ii.png": "Service II per PE",
          "latency_cdf.png": "Latency CDF", "k_and_slice_duration.png": "k and slice duration over time",
          "power_over_time.png": "Power over time", "power_per_module.png": "Power per module"}


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--report", required=True)
    ap.add_argument("--series")
    ap.add_argument("--vcd", help="a run's --vcd with '*threshold.value' '*delta_ts.value'")
    ap.add_argument("--power-timeline", help="a run's --power-timeline CSV (power over time without --series)")
    ap.add_argument("--out", help="folder for the PNGs (default: the --html folder)")
    ap.add_argument("--html", help="folder for index.html with the plots and the report's tables")
    a = ap.parse_args()
    out = a.out or a.html
    if not out:
        sys.exit("plot_run.py: give --out DIR, --html DIR or both")
    try:
        with open(a.report) as f:
            report = json.load(f)
    except (OSError, ValueError) as e:
        sys.exit(f"plot_run.py: cannot read the report {a.report}: {e}")
    os.makedirs(out, exist_ok=True)
    service_histograms(report, out)
    latency_cdfs(report, out)
    if a.series:
        fifo_occupancy(a.series, report, out)
    if a.vcd:
        k_and_slices(a.vcd, out)
    power_plots(report, a.power_timeline, out)
    print(f"plots -> {out}")
    if a.html:
        os.makedirs(a.html, exist_ok=True)
        plots = [(t, os.path.join(out, n)) for n, t in TITLES.items() if os.path.exists(os.path.join(out, n))]
        print(f"page -> {write_page(report, plots, a.html)}")


if __name__ == "__main__":
    main()
