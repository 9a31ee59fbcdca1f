#!/usr/bin/env python3
"""The same group at the stop value 25 (this study) against the headline's (stop value 1), paired
by scene and seed: what the stop value alone changes, on the reported scenes, for the planner
without and with the thesis gain. Reads only the committed summary.json files:

    python3 results/headline_stop25/compare_with_headline.py

Mean coverage (AUC) and time to 90 % coverage of the measured map, the longest stall below 90 %
(the recorded definition) and collisions; paired mean difference with a seeded percentile
bootstrap 95 % interval (2000 resamples) over the pairs where both runs have a value.
"""
import json
import pathlib
import random

HERE = pathlib.Path(__file__).resolve().parent
HEADLINE = HERE.parent / "headline" / "episodes"
GROUPS = ["conventional-conventional", "conservative-ssc"]


def load(folder, group):
    runs = {}
    for summary in sorted(folder.glob(group + "-large_flat_*-s*/summary.json")):
        s = json.loads(summary.read_text())
        runs[(s["scene"], s["seed"])] = s
    return runs


def metrics(s):
    t90 = s["time_to_coverage_s"].get("0.90")
    return {
        "AUC": s["coverage_auc"],
        "T90 (s)": t90 if t90 is not None else float("nan"),
        "longest stall (s)": s["longest_stall_below_0.90_s"],
        "collisions": s["collisions"],
    }


def bootstrap(diffs, seed=1, resamples=2000):
    rng = random.Random(seed)
    means = sorted(sum(rng.choice(diffs) for _ in diffs) / len(diffs) for _ in range(resamples))
    return means[int(0.025 * (resamples - 1))], means[int(0.975 * (resamples - 1))]


def main():
    print("| group | metric | pairs | stop 1 (headline) | stop 25 | difference [95 % CI] |")
    print("|---|---|---|---|---|---|")
    for group in GROUPS:
        new, old = load(HERE / "episodes", group), load(HEADLINE, group)
        keys = sorted(set(new) & set(old))
        for name in ["AUC", "T90 (s)", "longest stall (s)", "collisions"]:
            pairs = [(metrics(old[k])[name], metrics(new[k])[name]) for k in keys]
            pairs = [(a, b) for a, b in pairs if a == a and b == b]  # both finite
            if not pairs:
                continue
            diffs = [b - a for a, b in pairs]
            lo, hi = bootstrap(diffs)
            mean_old = sum(a for a, _ in pairs) / len(pairs)
            mean_new = sum(b for _, b in pairs) / len(pairs)
            fmt = "%.4f" if name == "AUC" else "%.1f"
            print(f"| {group} | {name} | {len(pairs)}/{len(keys)} | {fmt % mean_old} | "
                  f"{fmt % mean_new} | {fmt % (mean_new - mean_old)} [{fmt % lo}, {fmt % hi}] |")


if __name__ == "__main__":
    main()
