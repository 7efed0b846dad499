#!/usr/bin/env python3
"""Mutation pass over the readers (issue 18; not run by ctest): for each seed
file, 20 truncations, 60 single-byte flips and 20 four-byte 0x7fffffff
writes (seeded, so repeatable), each read by `edflow-vp inspect --json`
under `timeout 10`. Classes: crash (signal), hang (timeout), error (exit 1,
no event), error_after_events (exit 1 after counting the events before the
problem), accepted (same figures as the seed), accepted_different (other
figures: expected where a format has no checksum), accepted_more_events,
accepted_zero_events. Cases in the flagged classes are kept in OUTDIR.
Usage: mutation_pass.py EDFLOW_VP OUTDIR SEED...  (seeds: the shared
recordings and `edflow-vp convert` of them to every writer's format)."""
import json, os, random, subprocess, sys
vp, outdir = sys.argv[1], sys.argv[2]
seeds = sys.argv[3:]
random.seed(18)
os.makedirs(outdir, exist_ok=True)
def inspect(path):
    try:
        p = subprocess.run(['timeout', '10', vp, 'inspect', path, '--json'],
                           capture_output=True, timeout=30)
    except subprocess.TimeoutExpired:
        return 'hang', None, ''
    if p.returncode == 124: return 'hang', None, ''
    if p.returncode < 0 or p.returncode >= 128: return 'crash', None, p.stderr.decode(errors='replace')[-300:]
    ev = None
    try:
        j = json.loads(p.stdout)
        ev = (j['events'], j['first_t_us'], j['last_t_us'], j['on_fraction'], j['peak_rate_eps_1ms'], j['skipped'])
    except Exception: pass
    return ('accepted' if p.returncode == 0 else 'error'), ev, p.stderr.decode(errors='replace')[-200:]
totals = {}
for seed in seeds:
    data = open(seed, 'rb').read()
    kind, base, _ = inspect(seed)
    cases = []
    n = len(data)
    for k in range(1, 21): cases.append(('cut', data[: n * k // 21]))
    for k in range(60):
        i = random.randrange(n); b = bytearray(data); b[i] ^= random.choice([0x01, 0x80, 0xFF, 0x5A]); cases.append(('flip', bytes(b)))
    for k in range(20):
        i = random.randrange(n); b = bytearray(data); b[i:i+4] = b'\xff\xff\xff\x7f'; cases.append(('int', bytes(b)))
    name = os.path.basename(seed)
    ext = name.split('.', 1)[1] if '.' in name else 'bin'
    counts = {}
    for j, (how, b) in enumerate(cases):
        path = os.path.join(outdir, f'm.{ext}')
        open(path, 'wb').write(b)
        res, ev, err = inspect(path)
        key = res
        if res == 'error' and ev is not None and ev[0] > 0: key = 'error_after_events'
        if res == 'accepted' and ev is not None and base is not None and ev != base: key = 'accepted_different'
        if res == 'accepted' and ev is not None and base is not None and ev[0] > base[0]: key = 'accepted_more_events'
        if res == 'accepted' and ev is not None and ev[0] == 0: key = 'accepted_zero_events'
        counts[key] = counts.get(key, 0) + 1
        if key in ('crash', 'hang', 'accepted_more_events', 'accepted_zero_events') or (key == 'accepted_different' and ext in ('h5', 'aedat4')):
            keep = os.path.join(outdir, f'{key}_{name}_{j}.{ext}')
            open(keep, 'wb').write(b)
            print(f'  {name} case {j} ({how}): {key} events={ev} {err.strip()[:200]}', flush=True)
    print(f'{name}: base {base[0] if base else None} events; {dict(sorted(counts.items()))}', flush=True)
    for k, v in counts.items(): totals[k] = totals.get(k, 0) + v
print('TOTAL', sum(totals.values()), totals)
