#!/usr/bin/env python3
"""Full runs against re-timed ones (issue 22, retime/chain_retimer.h).

retime_equivalence.py EDFLOW_VP DATA_DIR [CONFIGS_PER_RECORDING]

On short windows of both shared recordings: one run records its work
trace; then, for seeded random timing configurations of the EDFLOW IP
(its FIFO depths and input full level, SFAST's and ABMOF's cycle
parameters, ColSad's NPC, the slice RAMs' ports), of the front end (the AER handshake cycles,
the sensor's backlog, the DVS FIFO's depth and almost-full margin)
and of the back end (the PL clock, USB FIFO depth and
throttle, link bandwidth, packet size and overhead, the IP's output
FIFO), a full run and `edflow-vp retime` must give the same figures for
every re-timed FIFO and PE (the front end's, the IP's and the back
end's), the host, the drops and the end time. A configuration the
re-timer flags (an event lost or skipped that the recording did not, or
the other way) is checked by a full run to really change them. Also: a configuration that makes the platform lose
events must be flagged at the first such event, not re-timed (a recording whose
DVS FIFO overflowed re-times where the same events are skipped); a
recorded run whose controller paused re-times in its configuration and
flags a faster ABMOF at the DVS FIFO if it skips other events; one
that makes ABMOF's half-full skip (thesis variant) skip other events is
flagged; a trace is
refused for another input or another function parameter; fifo-size
re-times the probes it covers and confirms the joint result by a full
run. Exits 1 naming the first difference.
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
IP, IP_INPUT, MUX = "top.edflow.", "top.edflow.ip_input", "top.davis_controller.multiplexer"
AER, DVS_FIFO, DVS_SM, SENSOR = ("top.aer_requests", "top.davis_controller.dvs_fifo",
                                 "top.davis_controller.dvs_state_machine", "top.sensor")
FRONT_STATS = {SENSOR: ("dropped_backlog_full",), DVS_SM: ("dropped_fifo_full", "row_words", "col_words"),
               MUX: ("throttled_time", "live_events")}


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
        "ip_fifos": {k: scrub(f) for k, f in r["fifos"].items() if k.startswith(IP)},
        "ip_pes": {k: scrub(p) for k, p in r["pes"].items() if k.startswith(IP)},
        "ip_work": {k: value(k, "work_time") for k in r["pes"] if k.startswith(IP)},
        "front_fifos": {k: scrub(r["fifos"][k]) for k in (AER, DVS_FIFO)},
        "front_pes": {k: scrub(r["pes"][k]) for k in FRONT_STATS},
        "front_stats": {g: {k: value(g, k) for k in ks} for g, ks in FRONT_STATS.items()},
    }


def throttled(r):
    """The DAVIS controller's pauses for the IP input's full level."""
    t = r["stats"][MUX]["throttled_time"]
    return t["value"] if isinstance(t, dict) else t


def lost(r):
    """What the run lost or skipped, where: counts and first events."""
    return [(d["place"], d["count"], d["first"] and d["first"]["event_index"]) for d in r["drops"]]


def flag_index(stderr):
    """The input event index a flag names ("event N (...")."""
    return int(stderr.split("event ", 1)[1].split(" ", 1)[0])


def first_difference(a, b):
    return report_diff.first_difference(a, b, ("full", "re-timed"))

def check_retimes_as_full(trace, args, tmp, what):
    """The recorded configuration, and it with a large USB FIFO, re-timed
    from `trace`: every figure as its full run's."""
    for sets in ([], ["--set", "usb.fifo_depth=20000", "--set", "usb.throttle_level=15000"]):
        mine, full = os.path.join(tmp, "same.retimed.json"), os.path.join(tmp, "same.full.json")
        run([VP, "run", "-q"] + args + sets + ["-r", full])
        run([VP, "retime", "-q", "--trace", trace] + args + sets + ["--json", mine])
        d = first_difference(figures(json.load(open(full))), figures(json.load(open(mine))))
        if d:
            sys.exit(f"FAIL: {what} re-timed with {sets}: {d}")



def chain_sets(rng):
    """Some of the IP's timing parameters, each with even odds."""
    pick = {
        "edflow.fifo.sfast_stream": [1, 2, 3, 10, 40], "edflow.fifo.abmof_input": [1, 2, 5, 70, 300],
        "edflow.fifo.abmof_event": [1, 2, 4, 30], "edflow.fifo.abmof_column": [1, 2, 3, 8],
        "sfast.timing.pre_ii": [1, 5, 9, 30], "sfast.timing.pre_rotation_ii": [1, 38, 200],
        "sfast.timing.rw_ii": [1, 7, 12], "sfast.timing.npc": [1, 2, 4, 16],
        "sfast.timing.condition2_cycles": [1, 3], "sfast.timing.combine_cycles": [1, 4],
        "abmof.timing.rotator_ii": [1, 5, 11], "abmof.timing.rotator_rotation_ii": [1, 38, 400],
        "abmof.timing.rw_idle_overhead": [0, 3], "abmof.timing.rw_overhead[1]": [0, 6, 60],
        "abmof.timing.reorder_overhead[0]": [0, 25, 90], "abmof.timing.colsad_overhead[2]": [0, 4, 70],
        "abmof.timing.rowsum_overhead[0]": [0, 4, 40], "abmof.timing.findmin_overhead": [0, 8, 30],
        "abmof.timing.feedback_ii": [1, 8, 12], "abmof.timing.feedback_rotation_ii": [1, 11, 100],
        "abmof.timing.stream_lead": [1, 3, 20], "match.npc[0]": [1, 3, 5], "match.npc[2]": [1, 2],
        "edflow.fifo.ip_input": [1003, 1024, 4096], "edflow.fifo.ip_throttle": [100, 1001],
        # The front end's (front_end_retimer.h): slower handshakes or a
        # small backlog lose events at 4x (flagged), the rest re-times.
        "aer.row_cycles": [8, 12, 14], "aer.col_cycles": [5, 8, 9], "aer.second_col_cycles": [3, 5, 7],
        "aer.sensor_backlog": [16, 256, 4096], "aer.dvs_fifo_depth": [64, 300, 2048, 8192],
        "aer.dvs_fifo_almost_full": [0, 2, 18],
        "clock_mhz": [80, 100, 125, 150],  # the PL clock: every PE's period
        # RWSlices' slice-RAM ports: one port per access kind doubles a
        # matched event's column steps (and its clears' cycles).
        "memory.ports": ["true_dual", "simple_dual", "single"],
    }
    return [f"{k}={rng.choice(v)}" for k, v in pick.items() if rng.random() < 0.5]


def random_sets(rng):
    # Small USB FIFOs hold the IP back at 4x (flagged); larger ones, and
    # throttles in the FIFO's upper half, mostly not (re-timed).
    depth = rng.choice([2, 5, 13, 40, 64, 120, 200, 500, 1000, 4096, 16384])
    return chain_sets(rng) + [f"usb.fifo_depth={depth}",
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
                # (every full run has a watchdog: a hang fails, exit 124);
                # the third single-port slice RAMs alone.
                sets = ([] if i == 0 else ["usb.fifo_depth=9", "usb.throttle_level=5"] if i == 1
                        else ["memory.ports=single"] if i == 2 else random_sets(rng))
                set_args = [a for s in sets for a in ("--set", s)]
                full = os.path.join(tmp, f"full{i}.json")
                mine = os.path.join(tmp, f"retimed{i}.json")
                run([VP, "run", "-q", "--max-wall-s", "60"] + src + set_args + ["-r", full])
                p = run([VP, "retime", "-q", "--trace", trace] + src + set_args + ["--json", mine], ok=(0, CHANGED))
                f = json.load(open(full))
                if p.returncode == CHANGED:
                    flagged += 1
                    # Flagged: what the run loses or skips must really
                    # change (or RWSlices' schedule is beyond the closed form).
                    b = lost(json.load(open(base)))
                    if lost(f) == b and "closed-form" not in p.stderr:
                        sys.exit(f"FAIL: {rec} {sets}: flagged ({p.stderr.strip()}) but the full run lost and "
                                 f"skipped as recorded ({b})")
                    continue
                retimed = json.load(open(mine))
                d = first_difference(figures(f), figures(retimed))
                if d:
                    sys.exit(f"FAIL: {rec} {sets}: {d}")
                # Every FIFO of a plain run is re-timed: none kept as recorded.
                if retimed["retime"]["fifos_as_recorded"]:
                    sys.exit(f"FAIL: {rec} {sets}: FIFOs said kept as recorded: {retimed['retime']['fifos_as_recorded']}")
                timed += 1
            # A configuration that makes the platform lose events (the IP
            # held back by a slow link, the DVS FIFO overflowing) is flagged
            # (on the 4x window: at the sample's real rate nothing overflows).
            if rec == LOSSY:
                check_lossy(src, trace, tmp, base_drops)
                check_paused_less(src, tmp)
                check_half_full_skip(src, tmp)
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
         "--fifo", "usb.fifo_depth", "--fifo", "edflow.fifo.output", "--fifo", "edflow.fifo.sfast_stream",
         "--fifo", "edflow.fifo.abmof_event", "--json", out])
    r = json.load(open(out))
    m = r["method"]
    if m["retimed_probes"] < 20 or m["full_run_probes"] != 2 or not r["joint"]["confirmed"]:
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
    if "event" not in p.stderr or not (AER in p.stderr or DVS_FIFO in p.stderr):
        sys.exit(f"FAIL: the flag does not name the event and the front end's place: {p.stderr}")
    check_front_drops(src, trace, tmp)


def check_front_drops(src, trace, tmp):
    """The front end's losses: a small AER backlog on a recording that lost
    nothing is flagged at the first event the full run loses, at the
    backlog. A recording whose DVS FIFO overflowed (the controller held by a
    slow SFAST) re-times in its own configuration and in one that skips the
    same events, drops and their first times included; a larger DVS FIFO is
    flagged at the first event it would pass."""
    small = ["--set", "aer.sensor_backlog=3"]
    full = os.path.join(tmp, "backlog.json")
    run([VP, "run", "-q"] + src + small + ["-r", full])
    firsts = [d["first"]["event_index"] for d in json.load(open(full))["drops"] if d["count"]]
    p = run([VP, "retime", "-q", "--trace", trace] + src + small, ok=(CHANGED,))
    if not firsts or AER not in p.stderr or flag_index(p.stderr) != min(firsts):
        sys.exit(f"FAIL: a lossy AER backlog was not flagged at the full run's first loss {firsts}: {p.stderr}")
    held = ["--set", "aer.dvs_fifo_depth=40", "--set", "edflow.fifo.ip_throttle=2", "--set", "sfast.timing.pre_ii=40"]
    held_t, held_r = os.path.join(tmp, "held.trace"), os.path.join(tmp, "held.json")
    run([VP, "run", "-q"] + src + held + ["--record-work", held_t, "-r", held_r])
    drops = [d for d in json.load(open(held_r))["drops"] if d["count"]]
    if [d["place"] for d in drops] != [DVS_SM]:
        sys.exit(f"FAIL: the held configuration does not skip at the DVS state machine only ({drops}): pick another")
    check_retimes_as_full(held_t, src + held, tmp, "a run skipping at the DVS FIFO")
    p = run([VP, "retime", "-q", "--trace", held_t] + src + held + ["--set", "aer.dvs_fifo_depth=2048"], ok=(CHANGED,))
    if DVS_FIFO not in p.stderr or "now pass" not in p.stderr or flag_index(p.stderr) != drops[0]["first"]["event_index"]:
        sys.exit(f"FAIL: a larger DVS FIFO was not flagged at the first skipped event {drops[0]['first']}: {p.stderr}")


def check_paused_less(src, tmp):
    """A run whose DAVIS controller paused for the IP (a slow ABMOF at 4x):
    its own configuration re-times identically; a faster one skips other
    events at the DVS FIFO (flagged there; its full run loses otherwise)
    or the same (re-timed identically)."""
    slow = ["--set", "abmof.timing.feedback_ii=40"]
    trace, full = os.path.join(tmp, "slow.trace"), os.path.join(tmp, "slow.json")
    run([VP, "run", "-q"] + src + slow + ["--record-work", trace, "-r", full])
    if throttled(json.load(open(full))) == 0:
        sys.exit("FAIL: the slow configuration did not make the controller pause: pick another")
    mine = os.path.join(tmp, "slow.retimed.json")
    run([VP, "retime", "-q", "--trace", trace] + src + slow + ["--json", mine])
    d = first_difference(figures(json.load(open(full))), figures(json.load(open(mine))))
    if d:
        sys.exit(f"FAIL: a paused run re-timed in its own configuration: {d}")
    # A faster ABMOF: the controller pauses less, the DVS FIFO skips other
    # events (flagged at the first) or the same (re-timed identically).
    fast = ["--set", "abmof.timing.feedback_ii=8"]
    fast_full = os.path.join(tmp, "fast.json")
    run([VP, "run", "-q"] + src + fast + ["-r", fast_full])
    p = run([VP, "retime", "-q", "--trace", trace] + src + fast + ["--json", mine], ok=(0, CHANGED))
    same = lost(json.load(open(fast_full))) == lost(json.load(open(full)))
    if p.returncode == CHANGED:
        if same or not (DVS_FIFO in p.stderr or AER in p.stderr):
            sys.exit(f"FAIL: a faster ABMOF flagged ({p.stderr.strip()}) but its full run lost as recorded: {same}")
    else:
        d = first_difference(figures(json.load(open(fast_full))), figures(json.load(open(mine))))
        if d:
            sys.exit(f"FAIL: a paused run re-timed for a faster ABMOF: {d}")


def skips(r):
    return sum(d["count"] for d in r["drops"] if d["place"].endswith("dvs_interface"))


def check_half_full_skip(src, tmp):
    """ABMOF's half-full skip (thesis variant) re-timed: a slow fine-scale
    ColSad at 4x makes it skip. Re-timed in the configuration it was
    recorded in, or in one that skips the same events, the figures are the
    full run's; a configuration that skips where the recording did not, or
    not where it did, is flagged at DVSInterface."""
    skip = src + ["--set", "abmof.skip_when_half_full=true"]
    slow = ["--set", "abmof.timing.colsad_overhead[0]=60"]
    quick_t, slow_t = os.path.join(tmp, "quick.trace"), os.path.join(tmp, "skips.trace")
    quick_r, slow_r = os.path.join(tmp, "quick.json"), os.path.join(tmp, "skips.json")
    run([VP, "run", "-q"] + skip + ["--record-work", quick_t, "-r", quick_r])
    run([VP, "run", "-q"] + skip + slow + ["--record-work", slow_t, "-r", slow_r])
    if skips(json.load(open(quick_r))) != 0 or skips(json.load(open(slow_r))) == 0:
        sys.exit("FAIL: the half-full configurations do not skip as expected (none, then some): pick others")
    check_retimes_as_full(slow_t, skip + slow, tmp, "a skipping run")
    for trace, sets, why in ((quick_t, slow, "did not have"), (slow_t, [], "would not happen")):
        p = run([VP, "retime", "-q", "--trace", trace] + skip + sets, ok=(CHANGED,))
        if why not in p.stderr or "dvs_interface" not in p.stderr or "event" not in p.stderr:
            sys.exit(f"FAIL: a changed half-full skip was not flagged at DVSInterface: {p.stderr}")


def refusals(rec, window, src, trace):
    """Another input, another function parameter: refused, named."""
    other = [r for r in RECORDINGS if r != rec][0]
    p = run([VP, "retime", "-q", "--trace", trace, "--input", os.path.join(DATA, other)] + window, ok=(REFUSED,))
    if "does not fit" not in p.stderr:
        sys.exit(f"FAIL: another input was not refused clearly: {p.stderr}")
    p = run([VP, "retime", "-q", "--trace", trace] + src + ["--set", "aer.dvs_fifo_width=16"], ok=(REFUSED,))
    if "aer.dvs_fifo_width" not in p.stderr:
        sys.exit(f"FAIL: an uncovered parameter was not named: {p.stderr}")
    # The search radius is the matcher's (the simulated camera has 3 only):
    # refused, saying so, not re-timed.
    p = run([VP, "retime", "-q", "--trace", trace] + src + ["--set", "abmof.timing.radius=5"], ok=(REFUSED,))
    if "abmof.timing.radius" not in p.stderr or "resource estimate only" not in p.stderr:
        sys.exit(f"FAIL: another search radius was not refused clearly: {p.stderr}")
    # A run the chain re-timer cannot replay is refused when recording.
    p = run([VP, "run", "-q"] + src + ["--set", "edflow.corner_detector=efast", "--record-work",
                                       trace + ".efast", "-r", os.devnull], ok=(REFUSED,))
    if "efast" not in p.stderr or os.path.exists(trace + ".efast"):
        sys.exit(f"FAIL: an EFAST run was not refused for recording: {p.stderr}")
    # Injected stalls are not in the trace: re-timed, the figures would differ.
    p = run([VP, "run", "-q"] + src + ["--set", f"stall.pes={MUX}", "--record-work", trace + ".stalls",
                                       "-r", os.devnull], ok=(REFUSED,))
    if "stall.pes" not in p.stderr or os.path.exists(trace + ".stalls"):
        sys.exit(f"FAIL: a run with injected stalls was not refused for recording: {p.stderr}")


main()
