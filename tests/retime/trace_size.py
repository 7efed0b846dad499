#!/usr/bin/env python3
"""The work trace's size (issue 22: at most 8 bytes per event on average).

trace_size.py EDFLOW_VP DATA_DIR

Records the work trace of the sparse sample (its large sensor-time deltas
were the hardest case) at real rate and at 4x and 8x time scale, and of
demo01's 8x window (which loses events before the IP, in the trace too),
and checks the trace's own count of its record bytes (the footer's
record_bytes, retime/work_trace.h) per event leaving the IP, and that the
file is no larger than that plus its key and footer. Exits 1 naming the
first recording over the target.
"""
import json
import os
import subprocess
import sys
import tempfile

VP, DATA = sys.argv[1], sys.argv[2]
TARGET = 8.0  # bytes per event
RUNS = [("davis346-sample.aedat4", []), ("davis346-sample.aedat4", ["--time-scale", "4"]),
        ("davis346-sample.aedat4", ["--time-scale", "8"]),
        ("davis346-emlb-demo01.aedat4", ["--to", "150000", "--time-scale", "8"])]


def footer_and_key(path):
    b = open(path, "rb").read()
    n = int.from_bytes(b[-8:], "little")
    first = b.index(b"\n")
    key_end = b.index(b"\n", first + 1)
    return json.loads(b[-8 - n:-8]), key_end + 1 + n + 8, len(b)


def main():
    bad = []
    with tempfile.TemporaryDirectory() as tmp:
        for rec, args in RUNS:
            trace = os.path.join(tmp, "t.work")
            p = subprocess.run([VP, "run", "-q", "-i", os.path.join(DATA, rec), "--record-work", trace,
                                "-r", os.devnull] + args, capture_output=True, text=True)
            if p.returncode != 0:
                sys.exit(f"FAIL: recording {rec} {args}: {p.stderr.strip()[-400:]}")
            foot, overhead, size = footer_and_key(trace)
            events, rb = foot["events"], foot["record_bytes"]
            if events == 0 or size != rb + overhead:
                sys.exit(f"FAIL: {rec} {args}: {events} events, {rb} record bytes, but {size} bytes of file "
                         f"({overhead} of key and footer)")
            per = rb / events
            print(f"{rec} {' '.join(args) or 'real rate'}: {events} events, {rb} bytes, {per:.3f} B/event")
            if per > TARGET:
                bad.append(f"{rec} {args}: {per:.3f} B/event")
    if bad:
        sys.exit("FAIL: over " + str(TARGET) + " bytes per event: " + "; ".join(bad))
    print("ok")


main()
