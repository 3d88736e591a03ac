#!/usr/bin/env python3
"""ctest bench_peers_skin: `regolith_peers run --skin` reaches the engine, and the
skin changes how many candidate pairs the list holds but no bit of the result
(bench/compare-peers.sh's SKIN relies on both).

    check_skin.py REGOLITH_PEERS
"""
import json
import subprocess
import sys


def run(peers, *extra):
    cmd = [peers, "run", "--kind", "spheres", "--elements", "3000", "--phase", "flowing", "--steps", "300",
           "--threads", "2", *extra]
    out = subprocess.run(cmd, check=True, capture_output=True, text=True).stdout
    return json.loads(out.strip().splitlines()[-1])


def main():
    peers = sys.argv[1]
    default = run(peers)
    thin_skin = default["skin"] / 8.0
    thin = run(peers, "--skin", repr(thin_skin))
    failures = []
    if abs(thin["skin"] - thin_skin) > 1e-6 * thin_skin:
        failures.append(f"--skin {thin_skin!r}: the run reports skin {thin['skin']}")
    if not thin["candidate_pairs"] < default["candidate_pairs"]:
        failures.append(f"a skin of {thin_skin:.3g} m holds {thin['candidate_pairs']} candidate pairs, "
                        f"not fewer than the default's {default['candidate_pairs']} at {default['skin']:.3g} m")
    if thin["state_hash"] != default["state_hash"]:
        failures.append(f"state hash {thin['state_hash']} at skin {thin_skin:.3g} m, "
                        f"{default['state_hash']} at the default")
    bad = subprocess.run([peers, "run", "--kind", "spheres", "--elements", "3000", "--skin", "-1"],
                         capture_output=True, text=True)
    if bad.returncode == 0 or "--skin" not in bad.stderr:
        failures.append(f"--skin -1 gave exit status {bad.returncode} and stderr {bad.stderr!r}")
    for f in failures:
        print("FAIL:", f)
    print(f"default skin {default['skin']:.4g} m: {default['candidate_pairs']} candidate pairs; "
          f"skin {thin['skin']:.4g} m: {thin['candidate_pairs']}; hashes {default['state_hash']} / "
          f"{thin['state_hash']}")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
