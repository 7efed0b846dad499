#!/usr/bin/env python3
"""Full runs against re-timed ones (issue 22, retime/back_end_retimer.h).

retime_equivalence.py EDFLOW_VP DATA_DIR [CONFIGS_PER_RECORDING]

On short windows of both shared recordings: one run records its work
trace; then, for seeded random back-end timing configurations (USB FIFO
depth and throttle, link bandwidth, packet size and overhead, the IP's
output FIFO), a full run and `edflow-vp retime` must give the same
figures for every re-timed FIFO and PE, the host, the drops and the end
time. A configuration the re-timer flags (the IP's timing would change)
is checked by a full run to really change it. Also: a configuration that
makes the platform lose events must be flagged, not re-timed; a trace is
refused for another input or another function parameter; fifo-size re-times
the probes it covers and confirms the joint result by a full run. Exits 1 naming
the first difference.
"""
import json
import os
import random
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
import report_diff  # noqa: E402

VP, DATA = sys.argv[1], sys.argv[2]
PER = int(sys.argv[3]) if len(sys.argv) > 3 else 24
RECORDINGS = {
    "davis346-emlb-demo01.aedat4": ["--from", "100000", "--to", "130000", "--time-scale", "4"],
    "davis346-sample.aedat4": ["--to", "60000"],
}
LOSSY = "davis346-emlb-demo01.aedat4"
REFUSED = 1  # exit code of an error
CHANGED = 3  # exit code of a configuration the re-timer cannot time
OUT, USB, PACKER, LINK, HOST = ("top.edflow.abmof_output", "top.usb_fifo", "top.output_packer",
                                "top.usb", "top.host")


def run(args, ok=(0,)):
    p = subprocess.run(args, capture_output=True, text=True)
    if p.returncode not in ok:
        sys.exit(f"FAIL: {' '.join(args)} exited {p.returncode}: {p.stderr.strip()[-600:]}")
    return p


def scrub(x):
    return report_diff.scrub(x, lambda path, k: k in ("desc", "unit"))


def figures(r):
    """What the re-timer must reproduce, from a report or its own JSON."""
    st = r["stats"]
    value = lambda g, k: st[g][k]["value"] if isinstance(st[g][k], dict) else st[g][k]
    return {
        "simulated_time_s": r["run"]["simulated_time_s"],
        "fifo_out": scrub(r["fifos"][OUT]), "fifo_usb": scrub(r["fifos"][USB]),
        "max_occupancy": {k: f["occupancy"]["max"] for k, f in r["fifos"].items()},
        "packer": r["pes"][PACKER], "link": r["pes"][LINK],
        "host": r["output"]["host"], "drops": r["drops"],
        "packer_stats": {k: value(PACKER, k) for k in ("words", "dropped_words", "throttled_time")},
        "flow_latency": scrub(st[PACKER]["flow_latency"]),
        "link_stats": {k: value(LINK, k) for k in ("packets", "bytes", "oversize_packets")},
        "packet_bytes": scrub(st[LINK]["packet_bytes"]),
        "host_stats": {k: value(HOST, k) for k in ("events", "results", "packets")},
        "host_latency": scrub(st[HOST]["latency"]),
    }


def first_difference(a, b):
    return report_diff.first_difference(a, b, ("full", "re-timed"))


def random_sets(rng):
    # Small USB FIFOs hold the IP back at 4x (flagged); larger ones, and
    # throttles in the FIFO's upper half, mostly not (re-timed).
    depth = rng.choice([2, 5, 13, 40, 64, 120, 200, 500, 1000, 4096, 16384])
    return [f"usb.fifo_depth={depth}",
            f"usb.throttle_level={rng.randint(max(1, depth // 2), depth - 1)}",
            # A slow link or small packets saturate the link at 4x (flagged).
            f"usb.bandwidth_mbyte_s={rng.choice([12.25, 20, 30, 40, 40, 55])}",
            f"usb.max_packet_bytes={rng.choice([16, 64, 512, 1024, 1024, 4096])}",
            f"usb.packet_overhead_bytes={rng.choice([0, 5, 20, 64])}",
            f"edflow.fifo.output={rng.choice([1, 2, 4, 20, 20, 64])}"]


def main():
    rng = random.Random(22)
    timed = flagged = 0
    per_rec = {}
    with tempfile.TemporaryDirectory() as tmp:
        for rec, window in RECORDINGS.items():
            src = ["--input", os.path.join(DATA, rec)] + window
            trace = os.path.join(tmp, rec + ".trace")
            base = os.path.join(tmp, rec + ".base.json")
            run([VP, "run", "-q"] + src + ["--record-work", trace, "-r", base])
            base_drops = sum(d["count"] for d in json.load(open(base))["drops"])
            for i in range(PER):
                # The first as recorded; the second the small USB FIFO of
                # docs/fifo_sizing.md that was reported to never finish
                # (every full run has a watchdog: a hang fails, exit 124).
                sets = ([] if i == 0 else ["usb.fifo_depth=9", "usb.throttle_level=5"] if i == 1
                        else random_sets(rng))
                set_args = [a for s in sets for a in ("--set", s)]
                full = os.path.join(tmp, f"full{i}.json")
                mine = os.path.join(tmp, f"retimed{i}.json")
                run([VP, "run", "-q", "--max-wall-s", "60"] + src + set_args + ["-r", full])
                p = run([VP, "retime", "-q", "--trace", trace] + src + set_args + ["--json", mine], ok=(0, CHANGED))
                f = json.load(open(full))
                if p.returncode == CHANGED:
                    flagged += 1
                    # Flagged: the IP's timing must really change (its
                    # output FIFO's writer waits differently).
                    b = json.load(open(base))["fifos"][OUT]["writer_blocked_time"]
                    if f["fifos"][OUT]["writer_blocked_time"] == b and i > 0:
                        sys.exit(f"FAIL: {rec} {sets}: flagged ({p.stderr.strip()}) but the full run's IP "
                                 f"output writer waited as recorded ({b} ps)")
                    continue
                d = first_difference(figures(f), figures(json.load(open(mine))))
                if d:
                    sys.exit(f"FAIL: {rec} {sets}: {d}")
                timed += 1
            # A configuration that makes the platform lose events (the IP
            # held back by a slow link, the DVS FIFO overflowing) is flagged
            # (on the 4x window: at the sample's real rate nothing overflows).
            if rec == LOSSY:
                check_lossy(src, trace, tmp, base_drops)
            refusals(rec, window, src, trace)
            per_rec[rec] = (timed - sum(t for t, _ in per_rec.values()), flagged - sum(f for _, f in per_rec.values()))
        check_fifo_size(tmp)
    if timed < 30:  # at least 30 configurations re-timed and identical, not flagged
        sys.exit(f"FAIL: only {timed} configurations re-timed ({flagged} flagged; per recording {per_rec})")
    print(f"ok: {timed} configurations identical, {flagged} flagged and confirmed by full runs "
          f"(identical, flagged per recording: {per_rec})")


def check_fifo_size(tmp):
    """fifo-size answers the FIFOs the re-timer covers by re-timing, and
    confirms the joint result by a full run."""
    out = os.path.join(tmp, "sizes.json")
    run([VP, "fifo-size", "-q", "-j", "2", "--input", os.path.join(DATA, "davis346-sample.aedat4"), "--to", "60000",
         "--fifo", "usb.fifo_depth", "--fifo", "edflow.fifo.output", "--json", out])
    r = json.load(open(out))
    m = r["method"]
    if m["retimed_probes"] < 10 or m["full_run_probes"] != 2 or not r["joint"]["confirmed"]:
        sys.exit(f"FAIL: fifo-size did not re-time its probes (method {m}, joint {r['joint']['history']})")


def check_lossy(src, trace, tmp, base_drops):
    lossy = ["--set", "usb.fifo_depth=2", "--set", "usb.throttle_level=1", "--set",
                     "usb.bandwidth_mbyte_s=0.5", "--set", "edflow.fifo.output=1"]
    full = os.path.join(tmp, "lossy.json")
    run([VP, "run", "-q", "--max-wall-s", "60"] + src + lossy + ["-r", full], ok=(0, 1))
    lost = sum(d["count"] for d in json.load(open(full))["drops"])
    if lost <= base_drops:
        sys.exit(f"FAIL: the lossy configuration lost {lost} (recorded {base_drops}): pick another")
    p = run([VP, "retime", "-q", "--trace", trace] + src + lossy, ok=(CHANGED,))
    if "event" not in p.stderr or OUT not in p.stderr:
        sys.exit(f"FAIL: the flag does not name the event and place: {p.stderr}")


def refusals(rec, window, src, trace):
    """Another input, another function parameter: refused, named."""
    other = [r for r in RECORDINGS if r != rec][0]
    p = run([VP, "retime", "-q", "--trace", trace, "--input", os.path.join(DATA, other)] + window, ok=(REFUSED,))
    if "does not fit" not in p.stderr:
        sys.exit(f"FAIL: another input was not refused clearly: {p.stderr}")
    p = run([VP, "retime", "-q", "--trace", trace] + src + ["--set", "aer.dvs_fifo_depth=100"], ok=(REFUSED,))
    if "aer.dvs_fifo_depth" not in p.stderr:
        sys.exit(f"FAIL: an uncovered parameter was not named: {p.stderr}")


main()
