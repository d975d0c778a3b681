#!/usr/bin/env python3
# SPDX-FileCopyrightText: 2026 MotionDex developers
# SPDX-License-Identifier: MIT
"""Measures two bounds of Ψ that an index over HuGaDB windows could prune with.

Neither is in the application; this asks whether either could give the 50×
speed-up issue 9 asks for at 110,259 windows (docs/exact-search.md, last
section). It is an independent re-implementation of the centred input and of
Ψ (k = 6) in numpy, not the application's code.

- groups: runs of G consecutive windows of one recording (the order in which a
  windowed library is enrolled). For each of Ψ's six vectors it keeps a centre
  (the sign-aligned mean) and a radius, and bounds every window of the run by
  the triangle inequality, as docs/exact-search.md (2) does for one take.
  It prints the mean radius per vector, and the share of the library in runs
  whose bound still reaches the k-th best Ψ τ (those an index would visit).
- gram: a bound that does not depend on the single vectors at all, so it stays
  put when nearly equal singular values swap their vectors between neighbouring
  windows. By Cauchy–Schwarz, Σᵢ bᵢ|uᵢ·vᵢ| ≤ √(B · Σᵢ uᵢᵀ Ĝ_P uᵢ), where Ĝ_P is
  the take's MᵀM over its trace (Σⱼ bⱼ vⱼvⱼᵀ ≼ Ĝ_P), and the same with the
  roles swapped for Σᵢ aᵢ|uᵢ·vᵢ|. It prints the share of windows whose bound
  reaches τ.

The queries are evenly spaced windows, each with its own recording left out,
as `motiondex-cli bench` asks them; top-10.

Needs numpy (Debian: apt-get install python3-numpy; the project's build and
tests do not). Usage:
    docs/bound-study.py groups [--hop 2] [--queries 40]
    docs/bound-study.py gram [--hop 8] [--queries 40]
"""
import argparse
import os

import numpy as np

WINDOW, K, TOP = 128, 6, 10


def walks(root):
    out = []
    for name in sorted(os.listdir(root)):
        if name.startswith("HuGaDB") and name.endswith(".txt"):
            x = np.loadtxt(os.path.join(root, name), comments="#", skiprows=4, usecols=range(38))
            if len(x) >= WINDOW:
                out.append(x)
    return out


def windows(recordings, hop, keep_gram):
    # Centred (each window on its own means), channels over the pooled within-window spread.
    squares, frames = np.zeros(38), 0
    for x in recordings:
        for j in range(0, len(x) - WINDOW + 1, 32):
            y = x[j:j + WINDOW]
            squares += ((y - y.mean(0)) ** 2).sum(0)
            frames += WINDOW
    scale = np.sqrt(squares / frames)
    weights, vectors, grams, recording = [], [], [], []
    for r, x in enumerate(recordings):
        y = x / scale
        s1 = np.vstack([np.zeros(38), np.cumsum(y, 0)])
        s2 = np.concatenate([np.zeros((1, 38, 38)), np.cumsum(y[:, :, None] * y[:, None, :], 0)])
        starts = np.arange(0, len(y) - WINDOW + 1, hop)
        sums = s1[starts + WINDOW] - s1[starts]
        g = (s2[starts + WINDOW] - s2[starts]) - np.einsum("ni,nj->nij", sums, sums) / WINDOW
        w, v = np.linalg.eigh(g)
        w, v = np.maximum(w[:, ::-1], 0), v[:, :, ::-1]
        weights.append(w[:, :K] / w.sum(1, keepdims=True))
        vectors.append(v[:, :, :K].transpose(0, 2, 1))
        if keep_gram:
            grams.append((g / np.trace(g, axis1=1, axis2=2)[:, None, None]).astype(np.float32))
        recording += [r] * len(starts)
    return (np.concatenate(weights), np.concatenate(vectors),
            np.concatenate(grams) if keep_gram else None, np.array(recording))


def psi_and_tau(a, v, q, recording):
    c = np.abs(np.einsum("nkd,kd->nk", v, v[q]))
    psi = 0.5 * ((a[q] + a) * c).sum(1)
    psi[recording == recording[q]] = -1.0
    return np.sort(psi)[-TOP]


def runs_of(recording, size):
    runs, i = [], 0
    while i < len(recording):
        j = i
        while j < len(recording) and recording[j] == recording[i] and j - i < size:
            j += 1
        runs.append((i, j))
        i = j
    return runs


def groups(a, v, recording, queries):
    for size in (8, 32, 128):
        runs = runs_of(recording, size)
        centre = np.zeros((len(runs), K, v.shape[2]))
        radius = np.zeros((len(runs), K))
        most_b = np.zeros((len(runs), K))
        for g, (i, j) in enumerate(runs):
            for k in range(K):
                x = v[i:j, k] * np.where(v[i:j, k] @ v[i, k] < 0, -1.0, 1.0)[:, None]
                c = x.mean(0)
                c /= np.linalg.norm(c)
                x *= np.where(x @ c < 0, -1.0, 1.0)[:, None]
                centre[g, k], radius[g, k] = c, np.linalg.norm(x - c, axis=1).max()
            most_b[g] = a[i:j].max(0)
        share = []
        for q in queries:
            tau = psi_and_tau(a, v, q, recording)
            u = v[q]
            d = np.minimum(np.linalg.norm(centre - u, axis=2), np.linalg.norm(centre + u, axis=2))
            loss = np.minimum(1.0, 0.5 * np.maximum(0.0, d - radius) ** 2)
            bound = 0.5 * ((a[q] + most_b) * (1.0 - loss)).sum(1)
            share.append(sum(j - i for (i, j), b in zip(runs, bound)
                             if b >= tau and recording[i] != recording[q]) / len(a))
        print(f"runs of {size} windows: {len(runs)} runs, mean radius per vector "
              f"{np.round(radius.mean(0), 3).tolist()}, windows in runs reaching tau: "
              f"mean {np.mean(share):.4f}, max {np.max(share):.4f}")


def gram(a, v, g, recording, queries):
    b_sum = a.sum(1)
    share = []
    for q in queries:
        tau = psi_and_tau(a, v, q, recording)
        u, a_sum = v[q], a[q].sum()
        b_part = np.minimum(b_sum, np.sqrt(b_sum * np.einsum("nij,ij->n", g, u.T @ u)))
        a_part = np.minimum(a_sum, np.sqrt(a_sum * np.einsum("nki,ij,nkj->n", v, g[q], v)))
        share.append(((0.5 * (a_part + b_part) >= tau) & (recording != recording[q])).sum() / len(a))
    print(f"windows whose gram bound reaches tau: mean {np.mean(share):.4f}, max {np.max(share):.4f}")


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("study", choices=("groups", "gram"))
    parser.add_argument("--hop", type=int)
    parser.add_argument("--queries", type=int, default=40)
    parser.add_argument("--data", default=os.path.join(os.path.dirname(__file__), "../../shared/data/hugadb"))
    args = parser.parse_args()
    hop = args.hop or (2 if args.study == "groups" else 8)
    a, v, g, recording = windows(walks(args.data), hop, args.study == "gram")
    queries = np.linspace(0, len(a) - 1, args.queries).astype(int)
    print(f"{len(a)} windows of 128 frames, hop {hop}; {args.queries} queries, top-{TOP}")
    if args.study == "groups":
        groups(a, v, recording, queries)
    else:
        gram(a, v, g, recording, queries)


if __name__ == "__main__":
    main()
