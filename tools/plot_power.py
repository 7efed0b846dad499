"""Power plots of one edflow-vp run (thesis Fig. 6.20, over time and per module).

Over time: from the report's power.series (run --series S --power: each
series window priced from its own actions) or from a --power-timeline CSV.
Per module: the whole run's power.power.modules, clock and idle control
against the activity part. Imported by plot_run.py.
"""
import csv
import os

import matplotlib.pyplot as plt

# The PEs and streams whose activity is stacked over time (leaves of the
# module tree: each watt once).
LEAVES = ["abmof.rw_slices", "abmof.col_sad", "abmof.row_summer", "abmof.find_stream_min", "abmof.control",
          "abmof.streams", "sfast.rw_sae", "sfast.streak_detector", "sfast.streak_ranker",
          "sfast.final_corner_checking", "sfast.pre_process_stream", "sfast.control", "sfast.streams",
          "aer", "usb"]


def series_from_report(report):
    """(t_ms, {name: [W]}, {module: [activity W]}, window_us) of power.series, or None."""
    s = report.get("power", {}).get("series")
    if not s:
        return None
    t = [k * s["window_us"] / 1e3 for k in range(s["windows"])]
    totals = {n: s[n] for n in ("total_dynamic_w", "edflow_dynamic_w", "activity_w")}
    modules = {m: v["activity_w"] for m, v in s.get("modules", {}).items()}
    return t, totals, modules, s["window_us"]


def series_from_timeline(path):
    """The same from a run --power-timeline CSV."""
    with open(path) as f:
        rows = list(csv.DictReader(f))
    if not rows:
        return None
    t = [float(r["t_start_s"]) * 1e3 for r in rows]
    totals = {n: [float(r[n]) for r in rows] for n in ("total_dynamic_w", "edflow_dynamic_w", "activity_w")}
    modules = {c[:-len(".activity_w")]: [float(r[c]) for r in rows] for c in rows[0] if c.endswith(".activity_w")}
    return t, totals, modules, (float(rows[0]["t_end_s"]) - float(rows[0]["t_start_s"])) * 1e6


def power_over_time(series, out, fitted_note):
    t, totals, modules, window_us = series
    fig, (top, bottom) = plt.subplots(2, 1, figsize=(8, 6.5), sharex=True)
    for name, label in (("total_dynamic_w", "total on-chip dynamic"), ("edflow_dynamic_w", "EDFLOW IP (SFAST + ABMOF)")):
        top.plot(t, totals[name], drawstyle="steps-post", label=label)
    top.set_ylabel("W")
    top.set_title(f"Power per {window_us / 1e3:g} ms window of simulated time ({fitted_note})", fontsize=9)
    top.legend(fontsize=7)
    top.grid(alpha=0.3)
    leaves = [m for m in LEAVES if m in modules and any(modules[m])]
    bottom.stackplot(t, [[1e3 * v for v in modules[m]] for m in leaves], labels=leaves, step="post")
    bottom.set_ylabel("activity part, mW")
    bottom.set_xlabel("simulated time, ms")
    bottom.legend(fontsize=6, ncol=5, loc="upper center", bbox_to_anchor=(0.5, -0.22))
    bottom.grid(alpha=0.3)
    fig.tight_layout()
    path = os.path.join(out, "power_over_time.png")
    fig.savefig(path, dpi=80)
    plt.close(fig)
    return path


def power_per_module(report, out, fitted_note):
    p = report.get("power", {}).get("power")
    if not p:
        return None
    mods = [m for m in LEAVES if m in p["modules"]]
    idle = [1e3 * p["modules"][m]["idle_w"] for m in mods]
    act = [1e3 * p["modules"][m]["activity_w"] for m in mods]
    fig, ax = plt.subplots(figsize=(8, 4))
    ax.barh(mods, idle, label="clock and idle control")
    ax.barh(mods, act, left=idle, label="activity")
    ax.invert_yaxis()
    ax.set_xlabel("mW (whole run)")
    ax.set_title(f"Power per module: total dynamic {p['total_dynamic_w']:.3f} W, EDFLOW "
                 f"{p['edflow_dynamic_w']:.3f} W, fixed (PS7, clocking, other PL) {p['fixed_w']:.3f} W\n"
                 f"({fitted_note})", fontsize=8)
    ax.tick_params(labelsize=7)
    ax.legend(fontsize=7)
    fig.tight_layout()
    path = os.path.join(out, "power_per_module.png")
    fig.savefig(path, dpi=80)
    plt.close(fig)
    return path


def fitted_note(report):
    c = report.get("power", {}).get("profile", {}).get("calibration", {})
    if not c:
        return "no profile"
    return (f"fitted factors: activity x{c.get('activity', 1):g}, idle x{c.get('idle', 1):g}, "
            f"fixed x{c.get('fixed', 1):g}")


def power_plots(report, timeline_csv, out):
    """The power plots there is data for; their paths."""
    note = fitted_note(report)
    paths = []
    series = series_from_report(report) or (series_from_timeline(timeline_csv) if timeline_csv else None)
    if series:
        paths.append(power_over_time(series, out, note))
    per_module = power_per_module(report, out, note)
    if per_module:
        paths.append(per_module)
    return paths
