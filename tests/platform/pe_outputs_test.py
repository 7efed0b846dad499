#!/usr/bin/env python3
"""Every PE's items_out is what it wrote, and each output has a latency.

pe_outputs_test.py EDFLOW_VP DATA_DIR

On a demo01 window (as recorded; time-scaled 4 with a 4-event AER
backlog, so that the sensor's writes are rejected; with usb.drop_when_full,
so that the packer drops words; with --power and the thesis variant) and
on a firmware run, each PE of the report must count as
items_out the items its FIFOs took (the report's fifos: "writer",
"pushes"; a PE writing several FIFOs counts each write, a rejected
non-blocking write is no output), the one writing the host (top.usb,
no FIFO) the words it sent (its bytes / 2), and one latency sample per
output. Exits 1 naming the first difference.
"""
import json
import os
import subprocess
import sys
import tempfile
from collections import defaultdict

VP, DATA = sys.argv[1], sys.argv[2]
DEMO = os.path.join(DATA, "davis346-emlb-demo01.aedat4")
WINDOW = ["--from", "100000", "--to", "130000"]
HOST_WRITER = "top.usb"
CASES = {
    "plain": WINDOW,
    "sensor rejects": WINDOW + ["--time-scale", "4", "--set", "aer.sensor_backlog=4"],
    "packer drops (usb.drop_when_full)": WINDOW + ["--time-scale", "4", "--set", "usb.drop_when_full=true",
                                                   "--set", "usb.fifo_depth=64", "--set", "usb.throttle_level=40"],
    "power, thesis variant": WINDOW + ["--power", "--variant", "thesis"],
}


def report(args, tmp, name):
    out = os.path.join(tmp, name + ".json")
    p = subprocess.run([VP, "run", "-i", DEMO, "-r", out] + args, capture_output=True, text=True)
    if p.returncode != 0:
        sys.exit(f"FAIL: {' '.join(args)} exited {p.returncode}: {p.stderr.strip()[-600:]}")
    with open(out) as f:
        return json.load(f)


def problems(r):
    pushes, writes = defaultdict(int), defaultdict(int)
    for f in r["fifos"].values():
        pushes[f["writer"]] += f["pushes"]
        writes[f["writer"]] += 1
    found = []
    for name, pe in r["pes"].items():
        out, lat = pe["items_out"], pe["latency_cycles"]["count"]
        if name == HOST_WRITER:
            want, what = r["stats"][name]["bytes"]["value"] // 2, "words sent to the host"
        elif writes[name]:
            want, what = pushes[name], f"pushes of the {writes[name]} FIFO(s) it writes"
        else:
            continue  # writes neither a FIFO nor the host: nothing to compare
        if out != want:
            found.append(f"{name}: items_out {out}, {what} {want}")
        if lat != out:
            found.append(f"{name}: {lat} latency samples for items_out {out}")
    return found


def main():
    failed = []
    with tempfile.TemporaryDirectory() as tmp:
        reports = {c: report(a, tmp, str(i)) for i, (c, a) in enumerate(CASES.items())}
        script = os.path.join(tmp, "keys.txt")
        with open(script, "w") as f:
            f.write("at 10 ms set k 1000\n")
        reports["firmware (--script)"] = report(WINDOW + ["--script", script], tmp, "firmware")
        for case, r in reports.items():
            failed += [f"{case}: {p}" for p in problems(r)]
        rejected = reports["sensor rejects"]["fifos"]["top.aer_requests"]["rejected"]
        dropped = reports["packer drops (usb.drop_when_full)"]["stats"]["top.output_packer"]["dropped_words"]["value"]
        if not rejected or not dropped:
            failed.append(f"the lossy cases lose nothing (AER rejected {rejected}, USB words dropped {dropped}): "
                          "they test no rejected write")
    for f in failed:
        print("FAIL:", f)
    if failed:
        sys.exit(1)
    print(f"pe_outputs: {len(reports)} reports, every PE's items_out and latency count its writes")


main()
