"""Comparing two edflow-vp JSON reports, for the scripts that check one
binary or one mode against another (tests/platform/same_outputs_as_base.py,
tests/retime/retime_equivalence.py).

scrub(j, drop, rename): a copy without the fields drop(path, key) names
(path: the keys above), every key and string passed through rename.
first_difference(a, b, names): None if a equals b, else where and how they
first differ, naming the two sides by `names`; keys in `b_may_add` may be
missing from a.
"""


def scrub(j, drop=lambda path, key: False, rename=lambda s: s, path=()):
    if isinstance(j, str):
        return rename(j)
    if isinstance(j, dict):
        return {rename(k): scrub(v, drop, rename, path + (k,)) for k, v in j.items() if not drop(path, k)}
    if isinstance(j, list):
        return [scrub(v, drop, rename, path) for v in j]
    return j


def first_difference(a, b, names=("a", "b"), b_may_add=frozenset(), path=""):
    if isinstance(a, dict) and isinstance(b, dict):
        for k in sorted(set(a) | set(b)):
            if k not in a and k in b_may_add:
                continue
            if k not in a or k not in b:
                return f"{path}/{k} only in {names[1] if k in b else names[0]}"
            d = first_difference(a[k], b[k], names, b_may_add, f"{path}/{k}")
            if d:
                return d
        return None
    if isinstance(a, list) and isinstance(b, list):
        if len(a) != len(b):
            return f"{path}: {len(a)} entries in {names[0]}, {len(b)} in {names[1]}"
        for i, (x, y) in enumerate(zip(a, b)):
            d = first_difference(x, y, names, b_may_add, f"{path}[{i}]")
            if d:
                return d
        return None
    return None if a == b else f"{path}: {names[0]} {str(a)[:60]}, {names[1]} {str(b)[:60]}"
