#!/usr/bin/env python3
"""The table of bench/compare-peers.sh from its JSON-lines results file:
median element-steps/s of each engine per case and thread count, the spread
(min-max) of the repeats, contacts per element, and the ratio regolith / each
peer (LIGGGHTS, LAMMPS, Yade) that ran the case."""
import json
import statistics
import sys

PEERS = [("liggghts", "LIGGGHTS"), ("lammps", "LAMMPS"), ("yade", "Yade")]

rows = [json.loads(line) for line in open(sys.argv[1]) if line.strip()]
rest = {r["engine"]: r for r in rows if "restitution" in r}
if rest:
    reg = rest.get("regolith", {})
    peers = ", ".join(f"{label} {rest[key].get('restitution')}" for key, label in PEERS if key in rest)
    print(f"restitution: regolith {reg.get('restitution')}, {peers}, "
          f"analytical (linear dashpot) {reg.get('analytical')}\n")

runs = [r for r in rows if "element_steps_per_s" in r]
groups = {}
for r in runs:
    key = (r["kind"], r["phase"], r["elements"], r["threads"])
    groups.setdefault(key, {}).setdefault(r["engine"], []).append(r)
present = [(key, label) for key, label in PEERS if any(key in g for g in groups.values())]

names = {"spheres": "B1", "clumps10": "B2"}


def summary(rs):
    if not rs:
        return None, "–", "–", 0
    v = [r["element_steps_per_s"] for r in rs]
    c = [r["contacts_per_element"] for r in rs if r.get("contacts_per_element") is not None]
    spread = f"{min(v):.3g}–{max(v):.3g}" if len(v) > 1 else "–"
    return statistics.median(v), spread, f"{statistics.median(c):.2f}" if c else "–", len(v)


def fmt(v, s, k):
    return f"{v:.3g} ({s}, n={k})" if v else "–"


engines = [("regolith", "regolith")] + present
head = ["case", "elements", "threads/ranks"]
head += [f"{label} element-steps/s (median, min–max)" for _, label in engines]
head += ["contacts/element " + " / ".join(label for _, label in engines)]
head += [f"ratio regolith/{label}" for _, label in present]
print("| " + " | ".join(head) + " |")
print("|" + "---|" * len(head))
for key in sorted(groups, key=lambda k: (names.get(k[0], k[0]), k[1] != "settled", k[2], k[3])):
    kind, phase, n, threads = key
    g = groups[key]
    stats = {name: summary(g.get(name, [])) for name, _ in engines}
    cells = [f"{names.get(kind, kind)} {phase}", f"{n:,}", str(threads)]
    cells += [fmt(stats[name][0], stats[name][1], stats[name][3]) for name, _ in engines]
    cells += [" / ".join(stats[name][2] for name, _ in engines)]
    rv = stats["regolith"][0]
    cells += [f"{rv / stats[name][0]:.2f}" if rv and stats[name][0] else "–" for name, _ in present]
    print("| " + " | ".join(cells) + " |")
