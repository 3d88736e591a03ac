#!/usr/bin/env python3
"""The table of bench/compare-peers.sh from its JSON-lines results file:
median element-steps/s of each engine per case and thread count, the spread
(min-max) of the repeats, contacts per element, and the ratio regolith/LIGGGHTS."""
import json
import statistics
import sys

rows = [json.loads(line) for line in open(sys.argv[1]) if line.strip()]
rest = {r["engine"]: r for r in rows if "restitution" in r}
if rest:
    reg = rest.get("regolith", {})
    lig = rest.get("liggghts", {})
    print(f"restitution: regolith {reg.get('restitution')}, LIGGGHTS {lig.get('restitution')}, "
          f"analytical (linear dashpot) {reg.get('analytical')}\n")

runs = [r for r in rows if "element_steps_per_s" in r]
groups = {}
for r in runs:
    key = (r["kind"], r["phase"], r["elements"], r["threads"])
    groups.setdefault(key, {}).setdefault(r["engine"], []).append(r)

names = {"spheres": "B1", "clumps10": "B2"}


def summary(rs):
    if not rs:
        return None, "–", "–", 0
    v = [r["element_steps_per_s"] for r in rs]
    c = [r["contacts_per_element"] for r in rs if r.get("contacts_per_element") is not None]
    spread = f"{min(v):.3g}–{max(v):.3g}" if len(v) > 1 else "–"
    return statistics.median(v), spread, f"{statistics.median(c):.2f}" if c else "–", len(v)


print("| case | elements | threads/ranks | regolith element-steps/s (median, min–max) | "
      "LIGGGHTS element-steps/s (median, min–max) | contacts/element regolith / LIGGGHTS | ratio regolith/LIGGGHTS |")
print("|---|---|---|---|---|---|---|")
for key in sorted(groups, key=lambda k: (k[0], k[1] != "settled", k[2], k[3])):
    kind, phase, n, threads = key
    g = groups[key]
    rv, rs, rc, rn = summary(g.get("regolith", []))
    lv, ls, lc, ln = summary(g.get("liggghts", []))
    ratio = f"{rv / lv:.2f}" if rv and lv else "–"

    def fmt(v, s, k):
        return f"{v:.3g} ({s}, n={k})" if v else "–"

    print(f"| {names.get(kind, kind)} {phase} | {n:,} | {threads} | {fmt(rv, rs, rn)} | {fmt(lv, ls, ln)} | "
          f"{rc} / {lc} | {ratio} |")
