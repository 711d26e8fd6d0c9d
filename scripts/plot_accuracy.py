#!/usr/bin/env python3
"""Plots dermis-bench sweep's CSV: error against the CPU reference vs GPU milliseconds, one curve per kernel
(and light-texture size), one panel per scene. Usage: plot_accuracy.py SWEEP.csv OUT.png"""
import csv
import sys
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    rows = list(csv.DictReader(open(sys.argv[1], newline="")))
    scenes = sorted({r["scene"] for r in rows})
    fig, axes = plt.subplots(1, len(scenes), figsize=(6 * len(scenes), 4.5), squeeze=False)
    for ax, scene in zip(axes[0], scenes):
        curves = defaultdict(list)
        for r in rows:
            if r["scene"] != scene:
                continue
            error = max(float(r["interior_r"]), float(r["interior_g"]), float(r["interior_b"]))
            curves[(r["kernel"], r["level"], r["size"])].append((float(r["total_ms"]), error, r["taps"]))
        for (kernel, level, size), points in sorted(curves.items()):
            points.sort()
            ax.plot([p[0] for p in points], [p[1] for p in points], marker="o",
                    label=f"{kernel}, level {level}, {size}²")
            for ms, error, taps in points:
                ax.annotate(taps, (ms, error), fontsize=7, textcoords="offset points", xytext=(3, 3))
        ax.set_title(scene)
        ax.set_xlabel("GPU time per frame, ms (timestamps)")
        ax.set_ylabel("relative RMSE, chart interiors (worst channel)")
        ax.set_xscale("log")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(sys.argv[2], dpi=90)


if __name__ == "__main__":
    main()
