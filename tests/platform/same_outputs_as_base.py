#!/usr/bin/env python3
"""Outputs of a restructuring against the binary it started from.

same_outputs_as_base.py BASE_EDFLOW_VP NEW_EDFLOW_VP SHARED_DIR

Runs both binaries on the shared recordings (run with --report, --rows and
--host-output, as built, the thesis variant, --power, named --set values;
golden; accuracy; resources) and requires every rows and host file to be
byte-identical and every JSON report identical except the fields that name
parameters (the config section, which changed shape by design) and the
wall-clock figures. Exits 1 naming the first differing file or field.
"""
import json
import os
import re
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
import report_diff  # noqa: E402

# Report fields that differ by design or by the machine's load.
VOLATILE = {("run", "wall_time_s"), ("run", "events_per_wall_s"), ("created",),
            # by design: each level of the hierarchy has its bound (sim/report_service.cpp)
            ("bottleneck", "by_module")}
# Entries the new binary adds by design: the USB FIFO priced as its own
# module and resource row (power/stream_fifos.h), outside Table 6.5's total.
NEW_BY_DESIGN = {"usb.fifo", "register_writes",  # and the register writes with their three times
                 "resources_unmodelled", "unmodelled"}  # the parts no public figure prices (power/resources.h)
PARAMETER_FIELDS = {"config", "parameters", "registers", "variant"}


# Instance names of the hierarchy that follows the block diagram (sim/block.h):
# a base binary with flat PE names is compared under the nested names.
_PE = r"(?<![/\w])"
_END = r"(?!\w)"
RENAMES = [
    (re.compile(r"\btop\.(dvs_state_machine|dvs_fifo|multiplexer)\b"), r"top.davis_controller.\1"),
    (re.compile(_PE + r"sfast_(pre_process_stream|rw_sae|streak_ranker|streak_detector|final_corner_checking|"
                r"output_combine)" + _END), r"sfast.\1"),
    (re.compile(_PE + r"efast_(rw_sae|sorted_idx|check_idx|output_combine)" + _END), r"efast.\1"),
    (re.compile(_PE + r"abmof_(dvs_interface|slice_rotator|density_check_and_feedback)" + _END), r"abmof.\1"),
    (re.compile(_PE + r"abmof_s([0-9])_(rw_slices|reorder_stream|col_sad|row_summer|find_stream_min|"
                r"get_init_offset)" + _END), r"abmof.s\1.\2"),
    # The AXI4-Lite bus belongs to the PL top, each register file to its block
    # (platforms/davis346zynq/davis346zynq.h); a base has them in the PS subsystem.
    (re.compile(r"\bps_subsystem\.axi_interconnect\b"), r"top.axi_interconnect"),
    (re.compile(r"\bps_subsystem\.(sfast|abmof)_regs\b"), r"top.edflow.\1.regs"),
    (re.compile(r"\bps_subsystem\.(event_mux|stream_switch)_regs\b"), r"top.davis_controller.\1_regs"),
    (re.compile(r"\bps_subsystem\.(stream_duplicate|events_generator)_regs\b"), r"top.\1_regs"),
]


# Arguments the new binary takes that a base from before the per-scale
# arrays (docs/parameters.md) spells with the former scalar names.
BASE_NAMES = {"match.npc[0]=": "match.npc_fine="}


def base_args(args, base_help):
    if "match.npc_fine" not in base_help:
        return args
    out = []
    for a in args:
        for new, old in BASE_NAMES.items():
            a = a.replace(new, old) if a.startswith(new) else a
        out.append(a)
    return out


def renamed(s):
    for pattern, new in RENAMES:
        s = pattern.sub(new, s)
    return s


def scrub(j):
    def drop(path, k):
        return (len(path) == 0 and k in PARAMETER_FIELDS) or (path[-1:] + (k,)) in VOLATILE or k == "wall_s"
    return report_diff.scrub(j, drop, renamed)


def first_difference(a, b):
    return report_diff.first_difference(a, b, ("base", "new"), NEW_BY_DESIGN)


# The PS side: console keys that read and write the IPs' registers, and the
# host's EP0 vendor requests (the register descriptions, their reset values
# and the status readers on both paths).
PS_SCRIPT = "at 0 ms show k\nat 0 ms show sfast_threshold\nat 0 ms show target\nat 20 ms set k 1000\nat 30 ms show k\n"
USB_SCRIPT = ("at 0 ms read sfast.threshold\nat 0 ms read abmof.average_target\n"
              "at 10 ms write sfast.config 0x504\nat 40 ms read sfast.corners_lo\n")


def scenarios(shared, workdir):
    data = os.path.join(shared, "data")
    golden = os.path.join(shared, "golden")
    for rec in ("davis346-sample.aedat4", "davis346-emlb-demo01.aedat4"):
        i = os.path.join(data, rec)
        for extra in ([], ["--variant", "thesis"], ["--power"],
                      ["--set", "match.npc[0]=2", "--set", "usb.fifo_depth=12000", "--set", "edflow.fifo.abmof_input=35"]):
            yield ("run", ["run", "--quiet", "-i", i] + extra, {"--report": "json", "--rows": "bytes", "--host-output": "bytes"})
    sample = os.path.join(data, "davis346-sample.aedat4")
    script, usb = os.path.join(workdir, "keys.txt"), os.path.join(workdir, "ep0.txt")
    with open(script, "w") as f:
        f.write(PS_SCRIPT)
    with open(usb, "w") as f:
        f.write(USB_SCRIPT)
    yield ("run", ["run", "--quiet", "-i", sample, "--firmware", "host", "--script", script, "--usb-control", usb],
           {"--report": "json", "--rows": "bytes", "--host-output": "bytes"})
    for g in ("davis346_sample", "synthetic_square"):
        i = os.path.join(golden, g + ".events.csv.gz")
        yield ("golden", ["golden", "--json", "--input", i], {"--out": "bytes", "stdout": "json"})
        yield ("golden", ["golden", "--json", "--input", i, "--variant", "thesis"], {"--out": "bytes", "stdout": "json"})
    yield ("accuracy", ["accuracy", "--input", os.path.join(data, "davis346-sample.aedat4"), "--mode", "dense,sfast"],
           {"--json": "json", "--csv": "csv_but_wall_s"})
    yield ("resources", ["resources", "--json"], {"stdout": "json"})
    yield ("resources", ["resources", "--json", "--set", "match.npc[0]=2"], {"stdout": "json"})


def run(tool, args, outputs, workdir, tag):
    files = {}
    cmd = [tool] + args
    for opt in outputs:
        if opt != "stdout":
            files[opt] = os.path.join(workdir, f"{tag}{opt.strip('-')}" + (".aedat4" if opt == "--host-output" else ""))
            cmd += [opt, files[opt]]
    p = subprocess.run(cmd, capture_output=True)
    if p.returncode != 0:
        sys.exit(f"{' '.join(cmd)}: exit {p.returncode}\n{p.stderr.decode(errors='replace')}")
    got = {}
    for opt, kind in outputs.items():
        raw = p.stdout if opt == "stdout" else open(files[opt], "rb").read()
        if kind == "json":
            got[opt] = scrub(json.loads(raw))
        elif kind == "csv_but_wall_s":  # its last column is the wall-clock time
            got[opt] = b"\n".join(line.rsplit(b",", 1)[0] for line in raw.split(b"\n"))
        else:
            got[opt] = raw
    return got


def main():
    base, new, shared = sys.argv[1:4]
    base_params = subprocess.run([base, "params"], capture_output=True).stdout.decode(errors="replace")
    n = 0
    with tempfile.TemporaryDirectory() as d:
        for name, args, outputs in scenarios(shared, d):
            a = run(base, base_args(args, base_params), outputs, d, "base")
            b = run(new, args, outputs, d, "new")
            for opt in outputs:
                if outputs[opt] != "json" and a[opt] != b[opt]:
                    sys.exit(f"{name} {' '.join(args)}: {opt} differs ({len(a[opt])} vs {len(b[opt])} bytes)")
                if outputs[opt] == "json":
                    diff = first_difference(a[opt], b[opt])
                    if diff:
                        sys.exit(f"{name} {' '.join(args)}: {opt} differs at {diff}")
                n += 1
    print(f"same outputs: {n} files from the base and the new binary")


if __name__ == "__main__":
    main()
