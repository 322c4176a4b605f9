#!/usr/bin/env python3
"""Morphs a pose pair from Python with the module isometric_morphing: the frames of three methods, the animated
glTF asset of the most isometric one, and a plot of each method's edge-length error over t (matplotlib).

usage: morph_sample_pair.py SOURCE.ply TARGET.ply OUTPUT_FOLDER
(the sample pair: examples/Isometric_morphing/data/finger0.ply and finger1.ply)
"""
import os
import sys

import matplotlib
matplotlib.use("Agg")  # files only, no window
import matplotlib.pyplot as plt
import numpy as np

import isometric_morphing as im


def read_ascii_ply(path):
    """The vertices (n, 3) and faces (lists of indices) of an ASCII PLY file whose vertices start with x y z."""
    with open(path) as lines:
        header = []
        for line in lines:
            header.append(line.split())
            if header[-1] == ["end_header"]:
                break
        counts = {words[1]: int(words[2]) for words in header if words[0] == "element"}
        rows = [line.split() for line in lines]
    n = counts["vertex"]
    V = np.array([[float(x) for x in row[:3]] for row in rows[:n]])
    F = [[int(i) for i in row[1:1 + int(row[0])]] for row in rows[n:n + counts["face"]]]
    return V, F


def main(source, target, folder):
    V0, F = read_ascii_ply(source)
    V1, F1 = read_ascii_ply(target)
    if F1 != F:
        sys.exit("the two poses must have the same faces")
    os.makedirs(folder, exist_ok=True)
    times = np.linspace(0, 1, 41)

    errors = {}
    for method in ["linear", "refined", "gauss-newton"]:
        morph = im.Morph(V0, V1, F, method=method)  # the setup, once
        poses = morph.poses(times)                  # (41, n, 3), on all cores
        errors[method] = [morph.metrics(t, V)["rms_rel_length_error"] for t, V in zip(times, poses)]
        print("%-13s worst RMS relative edge-length error %.4f (t = %.3f)" %
              (method, max(errors[method]), times[int(np.argmax(errors[method]))]))
    im.write_gltf(os.path.join(folder, "morph.glb"), F, poses, duration=2.0)  # the last method's frames

    plt.figure(figsize=(6, 3.5))
    for method, values in errors.items():
        plt.semilogy(times[1:-1], values[1:-1], label=method)  # the ends are the poses: no error
    plt.xlabel("t")
    plt.ylabel("RMS relative edge-length error")
    plt.legend()
    plt.grid(alpha=0.3)
    plt.tight_layout()
    plt.savefig(os.path.join(folder, "length_error.png"), dpi=100)
    print("wrote %s and %s" % (os.path.join(folder, "morph.glb"), os.path.join(folder, "length_error.png")))


if __name__ == "__main__":
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    main(*sys.argv[1:])
