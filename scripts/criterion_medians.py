#!/usr/bin/env python3
"""Print the median time of every criterion benchmark under target/criterion, as
`group/bench<TAB>median ns`. Usage: python3 scripts/criterion_medians.py [filter]"""
import json, os, sys

root = os.path.join(os.path.dirname(__file__), "..", "target", "criterion")
flt = sys.argv[1] if len(sys.argv) > 1 else ""
for dirpath, _, files in sorted(os.walk(root)):
    if os.path.basename(dirpath) == "new" and "estimates.json" in files:
        with open(os.path.join(dirpath, "benchmark.json")) as f:
            bench = json.load(f)
        with open(os.path.join(dirpath, "estimates.json")) as f:
            est = json.load(f)
        name = bench["full_id"]
        if flt in name:
            print("%s\t%.1f" % (name, est["median"]["point_estimate"]))
