"""One self-contained HTML page per edflow-vp run: the plots (embedded as
data: URIs, so the page is one file) and the report's tables. Imported by
plot_run.py (--html DIR). A line at the end of the page counts the images
the browser decoded; the test reads it in a headless chromium.
"""
import base64
import html
import os


def short(name):
    return name.replace("top.edflow.", "").replace("top.", "")


def table(headers, rows):
    head = "<tr>" + "".join(f"<th>{html.escape(str(h))}</th>" for h in headers) + "</tr>" if any(headers) else ""
    body = "".join("<tr>" + "".join(f"<td>{html.escape(str(c))}</td>" for c in r) + "</tr>" for r in rows)
    return f"<table>{head}{body}</table>"


def pct(x):
    return f"{100 * x:.2f} %" if x is not None else ""


def run_table(r):
    run, b = r["run"], r.get("bottleneck", {})
    edflow = b.get("by_module", {}).get("top.edflow", {})
    rows = [("input", r["input"]["path"]), ("SHA-256", r["input"]["sha256"][:16] + "..."),
            ("status", run["status"]), ("events in", run["events_in"]),
            ("simulated time", f"{run['simulated_time_s'] * 1e3:.3f} ms"), ("wall time", f"{run['wall_time_s']:.3f} s"),
            ("bounding PE", f"{short(b.get('pe', '?'))}: service {b.get('service_mean_cycles', 0):.1f} cycles per item, "
                            f"utilisation {pct(b.get('utilisation'))}")]
    if edflow:
        rows.append(("bounding PE of the IP", f"{short(edflow['pe'])}: service {edflow['service_mean_cycles']:.1f} "
                                              f"cycles per item, utilisation {pct(edflow['utilisation'])}"))
    return table(["", ""], rows)


def pe_table(r):
    rows = []
    for name, p in r["pes"].items():
        s, ii, lat = p.get("service_cycles", {}), p.get("ii_cycles", {}), p.get("latency_cycles", {})
        end = p.get("latency_stream_end_cycles", {})
        rows.append((short(name), p.get("items_in", ""), f"{s.get('mean', 0):.1f}", pct(s.get("utilisation")),
                     f"{ii.get('mean', 0):.1f}", f"{lat.get('p50', '')} / {lat.get('p99', '')}",
                     f"{end.get('p50', '')} / {end.get('p99', '')}" if end else "",
                     pct(p.get("starved_share")), pct(p.get("backpressure_share"))))
    return table(["PE", "items", "service II mean (cycles)", "utilisation", "achieved II mean", "latency p50 / p99",
                  "to last column p50 / p99", "starved", "back-pressured"], rows)


def fifo_table(r):
    rows = []
    for name, f in r["fifos"].items():
        occ, first = f["occupancy"], f.get("first_full")
        rows.append((short(name), f["depth"], occ["max"], f"{occ['mean']:.3f}", pct(occ["time_full_share"]),
                     f"{first['t_us']:.1f} us (write {first['write_index']})" if first else "never"))
    return table(["FIFO", "depth", "max", "mean", "time full", "first full"], rows)


def drop_table(r):
    rows = [(short(d["place"]), d["reason"], d["count"],
             f"{d['first']['t_us']:.1f} us (event {d['first']['event_index']})" if d.get("first") else "")
            for d in r["drops"] if d["count"]]
    return table(["place", "reason", "count", "first"], rows) if rows else "<p>No drops.</p>"


def power_table(r):
    p = r.get("power", {}).get("power")
    if not p:
        return "<p>No power section (run with --power).</p>"
    c = r["power"]["profile"].get("calibration", {})
    rows = [(m, f"{v['idle_w']:.5f}", f"{v['activity_w']:.5f}", f"{v['dynamic_w']:.5f}") for m, v in p["modules"].items()]
    rows.append(("fixed (PS7, clocking, other PL)", "", "", f"{p['fixed_w']:.4f}"))
    rows.append(("total on-chip dynamic", "", f"{p['activity_w']:.5f}", f"{p['total_dynamic_w']:.4f}"))
    note = (f"<p>Profile {html.escape(p['profile'])}. Fitted factors (power/profiles, [calibration]): activity "
            f"x{c.get('activity', 1):g}, idle x{c.get('idle', 1):g}, fixed x{c.get('fixed', 1):g}.</p>")
    return note + table(["module", "clock and idle W", "activity W", "dynamic W"], rows)


def findings_table(r):
    rows = [(f["code"], f.get("occurrences", ""), f.get("message", "")) for f in r.get("findings", [])]
    return table(["finding", "times", "what"], rows) if rows else "<p>No findings.</p>"


CHECK = """<p id="image-check">images: not checked (scripts off)</p>
<script>
window.addEventListener("load", () => {
  const imgs = [...document.images];
  const ok = imgs.filter(i => i.complete && i.naturalWidth > 0).length;
  const p = document.getElementById("image-check");
  p.textContent = `images: ${ok} of ${imgs.length} decoded`;
  p.dataset.decoded = ok; p.dataset.total = imgs.length;
});
</script>"""

STYLE = """body{font-family:sans-serif;margin:1.5em;max-width:1200px}table{border-collapse:collapse;margin:0.5em 0 1.5em}
td,th{border:1px solid #ccc;padding:2px 6px;font-size:12px;text-align:left}th{background:#eee}
img{max-width:100%;border:1px solid #ddd;margin:0.3em 0}h2{margin-top:1.2em}"""


def embedded(path):
    with open(path, "rb") as f:
        data = base64.b64encode(f.read()).decode()
    return f'<figure><img alt="{html.escape(os.path.basename(path))}" src="data:image/png;base64,{data}"></figure>'


def write_page(report, plots, out_dir):
    """plots: [(title, png path)]; returns the page's path."""
    title = f"edflow-vp run: {os.path.basename(report['input']['path'])}"
    parts = [f"<!DOCTYPE html><html><head><meta charset='utf-8'><title>{html.escape(title)}</title>"
             f"<style>{STYLE}</style></head><body><h1>{html.escape(title)}</h1>", run_table(report)]
    for heading, path in plots:
        parts.append(f"<h2>{html.escape(heading)}</h2>{embedded(path)}")
    parts += ["<h2>Processing elements</h2>", pe_table(report), "<h2>FIFOs</h2>", fifo_table(report),
              "<h2>Drops</h2>", drop_table(report), "<h2>Power</h2>", power_table(report),
              "<h2>Findings</h2>", findings_table(report), CHECK, "</body></html>"]
    path = os.path.join(out_dir, "index.html")
    tmp = path + ".tmp"
    with open(tmp, "w") as f:
        f.write("\n".join(parts))
    os.replace(tmp, path)
    return path
