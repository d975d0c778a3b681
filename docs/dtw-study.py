#!/usr/bin/env python3
# SPDX-FileCopyrightText: 2026 MotionDex developers
# SPDX-License-Identifier: MIT
"""Compares Ψ with dynamic time warping on held-out Auslan sessions.

Issue 9 asks for a top-1 of 98% on a held-out Auslan session and names DTW
1-NN (Sakoe–Chiba band of 10%) as the peers' method. This measures, on the
same splits as `motiondex-cli eval --holdout tctoddS --calibration-group
folder` (a library of sessions 1–5 without S, the attempts of S as queries;
"her" is "his_hers"), the top-1 of:

- psi: Ψ (k = 6) over the whole library, the application's answer;
- dtw: DTW 1-NN over the whole library, the cost the sum of squared frame
  differences along the path; dtw-norm: the same over n + m (the path's
  longest length), so long takes are not penalised for their length;
- rerank-N / rerank-norm-N: Ψ's N best takes reordered by DTW (norm).

Every take is centred on its own channel means and divided by the library's
spread of centred values, per channel (the application's `centred` input,
which `docs/results.md` chose for glove data). It is an independent numpy
re-implementation, not the application's code: its Ψ top-1 per split matches
`motiondex-cli eval` to the digit.

The choice of N is made on the tuning splits (sessions 1–5, each held out in
turn, the others as library): the variant with the best mean top-1 there.
Session 6 is the report split. Takes about 15 minutes (DTW against every
library take is vectorised over the library, not over the path).

--verdict compares verdict scores instead, calibrated on the library as
`verdict()` says (a simplification of the application's: pooled thresholds
only, no label's own).

Needs numpy (Debian: apt-get install python3-numpy; the project's build and
tests do not). Usage:
    docs/dtw-study.py [--data ../shared/data/auslan-hq] [--splits 1,2,3,4,5,6] [--band 0.1]
    docs/dtw-study.py --verdict [--rate 0.05] [--splits 1,2,3,4,5] [--exclude LABEL,...] [--dtw-matches 10]
    docs/dtw-study.py --orders --splits 1,2,3,4,5
    docs/dtw-study.py --rates --splits 1,2,3,4,5
    docs/dtw-study.py --take-scale --splits 1,2,3,4,5
    docs/dtw-study.py --ceiling [--splits 1,2,3,4,5,6] [--exclude LABEL,...]
"""
import argparse
import os
import re

import numpy as np

K = 6
RERANK = (3, 5, 10, 20)


def load(root):
    takes = []
    for session in range(1, 7):
        folder = os.path.join(root, f"tctodd{session}")
        for name in sorted(os.listdir(folder)):
            if name.endswith(".tsd"):
                label = re.sub(r"-\d+\.tsd$", "", name)
                label = "his_hers" if label == "her" else label.rstrip("_")  # as the application names it
                takes.append((session, label, np.loadtxt(os.path.join(folder, name), ndmin=2)))
    return takes


def signature(x):
    weights, vectors = np.linalg.eigh(x.T @ x)
    weights, vectors = np.maximum(weights[::-1], 0), vectors[:, ::-1]
    return weights[:K] / weights.sum(), vectors[:, :K]


def psi(q, p):
    return 0.5 * np.sum((q[0] + p[0]) * np.abs(np.sum(q[1] * p[1], 0)))


class Library:
    """The library's takes padded to one length, for DTW against all of them at once."""

    def __init__(self, takes, band):
        self.lengths = np.array([len(x) for x in takes])
        longest = self.lengths.max()
        self.frames = np.zeros((len(takes), longest, takes[0].shape[1]))
        for j, x in enumerate(takes):
            self.frames[j, :len(x)] = x
        self.band = band

    def dtw(self, q):
        """Cost of the best warping path from q to every library take, Sakoe–Chiba band."""
        n, lengths = len(q), self.lengths
        width = np.maximum(np.ceil(self.band * np.maximum(n, lengths)), np.abs(n - lengths))
        widest = int(width.max())
        count, longest = self.frames.shape[0], self.frames.shape[1]
        columns = np.arange(1, longest + 1)
        previous = np.full((count, longest + 1), np.inf)
        previous[:, 0] = 0.0
        for i in range(1, n + 1):
            cost = ((self.frames - q[i - 1]) ** 2).sum(-1)
            current = np.full((count, longest + 1), np.inf)
            for j in range(max(1, i - widest), min(longest, i + widest) + 1):
                best = np.minimum(np.minimum(previous[:, j - 1], previous[:, j]), current[:, j - 1])
                current[:, j] = cost[:, j - 1] + best
            outside = (np.abs(columns - i)[None, :] > width[:, None]) | (columns[None, :] > lengths[:, None])
            current[:, 1:][outside] = np.inf
            previous = current
        return previous[np.arange(count), lengths]


def prepare(takes, held_out, excluded=()):
    """A tuning or report split: the library's normalised takes, Ψ's vectors, and a normaliser for queries."""
    library = [t for t in takes if t[0] <= 5 and t[0] != held_out and t[1] not in excluded]
    queries = [t for t in takes if t[0] == held_out]
    centred = np.vstack([x - x.mean(0) for _, _, x in library])
    scale = centred.std(0)
    scale[scale < 1e-9] = 1.0

    def normalise(x):
        return (x - x.mean(0)) / scale

    frames = [normalise(x) for _, _, x in library]
    signatures = [signature(x) for x in frames]
    weights = np.array([w for w, _ in signatures])
    vectors = np.array([v for _, v in signatures])
    return library, queries, normalise, frames, weights, vectors


def psi_all(query, weights, vectors):
    """Ψ of the query against every library take at once."""
    a, u = query
    return 0.5 * np.sum((a[None, :] + weights) * np.abs(np.einsum("nk,lnk->lk", u, vectors)), 1)


def top1(takes, held_out, band):
    library, queries, normalise, frames, weights, vectors = prepare(takes, held_out)
    labels = [label for _, label, _ in library]
    index = Library(frames, band)
    right = {}

    def count(name, take, label):
        right[name] = right.get(name, 0) + (labels[take] == label)

    for _, label, x in queries:
        q = normalise(x)
        scores = psi_all(signature(q), weights, vectors)
        order = np.argsort(-scores, kind="stable")
        cost = index.dtw(q)
        normed = cost / (len(q) + index.lengths)
        count("psi", order[0], label)
        count("dtw", int(np.argmin(cost)), label)
        count("dtw-norm", int(np.argmin(normed)), label)
        for n in RERANK:
            top = order[:n]
            count(f"rerank-{n}", int(top[np.argmin(cost[top])]), label)
            count(f"rerank-norm-{n}", int(top[np.argmin(normed[top])]), label)
    return {name: 100.0 * hits / len(queries) for name, hits in right.items()}


class Evidence:
    """What a query's verdict reads from a split's library, as the application's calibration
    and a query read it: Ψ against every visible take, DTW over Ψ's best `dtw_matches` (at
    least 10), the label DTW picks among Ψ's best 5, and, for a label, Ψ's ratio, DTW's ratio
    over the best 10 and over the best `dtw_matches`, and DTW's cost to its nearest take there."""

    def __init__(self, split, band, dtw_matches=10):
        self.library, self.queries, self.normalise, self.frames, self.weights, self.vectors = split
        self.labels = np.array([label for _, label, _ in self.library])
        self.sessions = np.array([session for session, _, _ in self.library])
        self.lengths = np.array([len(x) for x in self.frames])
        self.band, self.dtw_matches = band, dtw_matches

    def __call__(self, q, visible):
        labels = self.labels
        scores = np.where(visible, psi_all(signature(q), self.weights, self.vectors), -np.inf)
        order = np.argsort(-scores, kind="stable")[:max(10, self.dtw_matches)]
        order = order[np.isfinite(scores[order])]
        cost = Library([self.frames[i] for i in order], self.band).dtw(q) / (len(q) + self.lengths[order])

        def psi_ratio(label):
            own, other = scores[visible & (labels == label)], scores[visible & (labels != label)]
            return (1.0 - (other.max() if other.size else 0.0)) / max(1e-12, 1.0 - own.max())

        picked = labels[order[int(np.argmin(cost[:5]))]]
        ten, ten_cost = labels[order[:10]], cost[:10]
        others = ten_cost[ten != picked]
        few, few_cost = labels[order[:self.dtw_matches]], cost[:self.dtw_matches]
        few_others = few_cost[few != picked]
        nearest = few_cost[few == picked].min()
        return {"psi-label": labels[order[0]], "psi-ratio": psi_ratio(labels[order[0]]), "picked": picked,
                "picked-psi-ratio": psi_ratio(picked),
                "dtw-ratio": others.min() / max(ten_cost[ten == picked].min(), 1e-12) if others.size else 10.0,
                "dtw-min-ratio": few_others.min() / max(nearest, 1e-6) if few_others.size else np.inf,
                "nearest": nearest}

    def calibration(self):
        """Every library take asked of the rest with its session left out, then with its label
        left out as well (an unknown motion): (the take's label, its evidence) pairs of each kind."""
        known, unknown = [], []
        for j, (session, label, _) in enumerate(self.library):
            other_sessions = self.sessions != session
            known.append((label, self(self.frames[j], other_sessions)))
            unknown.append((label, self(self.frames[j], other_sessions & (self.labels != label))))
        return known, unknown


def verdict(takes, held_out, band, rate, excluded=(), dtw_matches=10):
    """Verdict scores, calibrated as the application does (simplified: pooled thresholds only).

    Every library take queries the rest with its session left out (a sample of a right or a
    wrong answer), and again with its label left out as well (an unknown motion); the match
    threshold is the score above which `rate` of the wrong and unknown samples remain.
    - psi: the application's ratio, (1 − Ψ of the best other label) / (1 − Ψ of the best match);
    - rerank-psi: the same ratio for the label DTW picks among Ψ's best 5;
    - rerank-dtw: that label, scored by DTW: the nearest take of another label among Ψ's best
      10 over its nearest take (10 when the 10 hold no other label);
    - rerank-min: that label, scored by the lesser of its rerank-psi and DTW's ratio over Ψ's
      best 10 (DTW's ratio infinite when they hold no other label): the application's
      `ratio-dtw` score (core/verdict.h); with --dtw-matches N, DTW's ratio over the best N.
    Labels in `excluded` are left out of the library; their queries count as unknown motions.
    """
    evidence = Evidence(prepare(takes, held_out, excluded), band, dtw_matches)

    def answers(e):
        return {"psi": (e["psi-label"], e["psi-ratio"]), "rerank-psi": (e["picked"], e["picked-psi-ratio"]),
                "rerank-dtw": (e["picked"], e["dtw-ratio"]),
                "rerank-min": (e["picked"], min(e["picked-psi-ratio"], e["dtw-min-ratio"]))}

    wrong = {}
    known, unknown = evidence.calibration()
    for label, e in known + unknown:
        for name, (picked, score) in answers(e).items():
            if picked != label:
                wrong.setdefault(name, []).append(score)
    thresholds = {name: np.quantile(values, 1.0 - rate) for name, values in wrong.items()}
    queries = [(label, answers(evidence(evidence.normalise(x), np.ones(len(evidence.library), bool))))
               for _, label, x in evidence.queries]
    return tally(queries, excluded, lambda name, score: score >= thresholds[name])


def ceiling(takes, held_out, band, excluded=(), dtw_matches=10, wrong_limit=0.01, unknown_limit=0.03):
    """The most right answers any one threshold on a score could accept (%), chosen in hindsight
    on the split's own queries: the lowest threshold at which at most `wrong_limit` of the
    enrolled queries get *match* with a wrong label and at most `unknown_limit` of the unknown
    ones get *match*. Not a result: a bound on what calibrating a threshold better could give,
    whatever the calibration. A score whose ceiling is below a target cannot meet it."""
    evidence = Evidence(prepare(takes, held_out, excluded), band, dtw_matches)
    scores = {"psi": lambda e: (e["psi-label"], e["psi-ratio"]),
              "rerank-min": lambda e: (e["picked"], min(e["picked-psi-ratio"], e["dtw-min-ratio"]))}
    visible = np.ones(len(evidence.library), bool)
    answers = [(label, evidence(evidence.normalise(x), visible)) for _, label, x in evidence.queries]
    result = {}
    for name, score_of in scores.items():
        right, wrong, unknown = [], [], []
        for label, e in answers:
            picked, score = score_of(e)
            (unknown if label in excluded else right if picked == label else wrong).append(score)
        enrolled = len(right) + len(wrong)
        best = 0
        result[f"{name} threshold"] = float("inf")  # none: not even the highest right score keeps within
        for t in sorted(set(right)):
            if (sum(w >= t for w in wrong) <= wrong_limit * enrolled
                    and sum(u >= t for u in unknown) <= unknown_limit * max(1, len(unknown))):
                best = sum(r >= t for r in right)
                result[f"{name} threshold"] = t  # the hindsight threshold itself
                break
        result[f"{name} top-1"] = 100.0 * len(right) / enrolled
        result[f"{name} ceiling"] = 100.0 * best / enrolled
    return result


def tally(queries, excluded, accepts):
    """Top-1 and the verdict's shares (%) over a split's queries: (label, {name: (picked, score)})."""
    counts = {}
    enrolled = sum(label not in excluded for label, _ in queries)
    for label, answer in queries:
        for name, (picked, score) in answer.items():
            c = counts.setdefault(name, [0, 0, 0, 0])
            accepted = accepts(name, score)
            if label in excluded:
                c[3] += accepted
            else:
                c[0] += picked == label
                c[1] += picked == label and accepted
                c[2] += picked != label and accepted
    result = {}
    for name, (top, right, wrong_accepted, unknown_accepted) in counts.items():
        result[f"{name} top-1"] = 100.0 * top / enrolled
        result[f"{name} match-right"] = 100.0 * right / enrolled
        result[f"{name} match-wrong"] = 100.0 * wrong_accepted / enrolled
        if enrolled < len(queries):
            result[f"{name} unknown-accepted"] = 100.0 * unknown_accepted / (len(queries) - enrolled)
    return result


def regions(takes, held_out, band, rate, excluded=(), dtw_matches=10):
    """The verdict as two or three tests instead of one score (2026-12-25), for the label DTW
    picks among Ψ's best 5: Ψ's ratio ≥ t₁, DTW's ratio over the best N ≥ t₂, and how near the
    nearest take of that label is against that label's usual nearest distance (its median over
    the library's right answers, pooled below 3) ≥ t₃. The thresholds are chosen on the
    calibration samples alone: the most right answers among them for at most `rate` of the
    wrong and unknown ones, on a grid of the wrong samples' quantiles (every 5% up to 80%, then
    every 0.25%).
    - min: one threshold on the lesser of the two ratios (t₁ = t₂, no t₃): rerank-min of verdict();
    - pair: t₁ and t₂ chosen apart;
    - min+near: the lesser of the ratios and the nearness;
    - three: all three apart."""
    evidence = Evidence(prepare(takes, held_out, excluded), band, dtw_matches)
    known, unknown = evidence.calibration()
    right_nearest = {}
    for label, e in known:
        if e["picked"] == label:
            right_nearest.setdefault(label, []).append(e["nearest"])
    pooled = np.median(np.concatenate([v for v in right_nearest.values()]))
    usual = {label: np.median(v) if len(v) >= 3 else pooled for label, v in right_nearest.items()}

    def features(e):
        """Ψ's ratio, DTW's ratio, the nearness, and the lesser of the two ratios."""
        near = usual.get(e["picked"], pooled) / max(e["nearest"], 1e-12)
        psi, dtw = e["picked-psi-ratio"], e["dtw-min-ratio"]
        return np.array([psi, dtw, near, min(psi, dtw)])

    wrong = np.array([features(e) for label, e in known + unknown if e["picked"] != label])
    right = np.array([features(e) for label, e in known if e["picked"] == label])
    levels = np.unique(np.concatenate([np.linspace(0.0, 0.8, 17), np.linspace(0.8, 1.0, 81)]))

    def grid(w, r):
        """Per feature, candidate thresholds and which samples they accept (rows: thresholds)."""
        t = np.concatenate([[-np.inf], np.quantile(w[np.isfinite(w)], levels)])
        return t, w[None, :] >= t[:, None], r[None, :] >= t[:, None]

    def best(columns):
        """The thresholds (one per column) accepting the most right samples for ≤ rate of the wrong."""
        grids = [grid(w, r) for w, r in columns]
        chosen, most = None, -1
        for index in np.ndindex(*[len(g[0]) for g in grids[:-1]]):
            w, r = np.ones(len(wrong), bool), np.ones(len(right), bool)
            for g, i in zip(grids, index):
                w, r = w & g[1][i], r & g[2][i]
            last = grids[-1]
            ok = (last[1] & w).mean(1) <= rate
            if ok.any():
                counts = np.where(ok, (last[2] & r).sum(1), -1)
                j = int(np.argmax(counts))
                if counts[j] > most:
                    most, chosen = counts[j], [g[0][i] for g, i in zip(grids, index)] + [last[0][j]]
        return chosen

    tests = {"min": [3], "pair": [0, 1], "min+near": [3, 2], "three": [0, 1, 2]}  # columns of features()
    chosen = {name: best([(wrong[:, c], right[:, c]) for c in columns]) for name, columns in tests.items()}
    print(f"  session {held_out}: thresholds " + "; ".join(
        f"{name} " + ", ".join(f"{t:.3g}" for t in ts) for name, ts in chosen.items()), flush=True)

    queries = []
    for _, label, x in evidence.queries:
        e = evidence(evidence.normalise(x), np.ones(len(evidence.library), bool))
        f = features(e)
        queries.append((label, {name: (e["picked"], f[columns]) for name, columns in tests.items()}))
    return tally(queries, excluded, lambda name, v: all(a >= t for a, t in zip(v, chosen[name])))


def orders(takes, held_out, band):
    """How Ψ's best N (5, 10) are reordered: by DTW over n + m alone (the application), by DTW
    times (1 − Ψ) or its square (a take Ψ finds much closer needs a larger DTW lead to lose its
    place), or by the sum of the two ranks. DTW only against Ψ's 10 best, so a split takes seconds."""
    library, queries, normalise, frames, weights, vectors = prepare(takes, held_out)
    labels = [label for _, label, _ in library]
    right = {}
    for _, label, x in queries:
        q = normalise(x)
        scores = psi_all(signature(q), weights, vectors)
        best = np.argsort(-scores, kind="stable")[:10]
        nearest = Library([frames[j] for j in best], band)
        cost, p = nearest.dtw(q) / (len(q) + nearest.lengths), scores[best]
        right["psi"] = right.get("psi", 0) + (labels[best[0]] == label)
        for n in (5, 10):
            c, d = cost[:n], 1.0 - p[:n]
            ranks = np.arange(n) + np.argsort(np.argsort(c, kind="stable"), kind="stable")
            for name, key in ((f"dtw-{n}", c), (f"dtw*(1-psi)-{n}", c * d), (f"dtw*(1-psi)^2-{n}", c * d * d),
                              (f"rank-sum-{n}", ranks)):
                right[name] = right.get(name, 0) + (labels[best[int(np.argmin(key))]] == label)
    return {name: 100.0 * hits / len(queries) for name, hits in right.items()}


def rates(takes, held_out, band):
    """Ψ's best 5 (10) reordered by DTW on the values and, beside them, each channel's rate of change
    (central differences, np.gradient) over the library's spread of it, times a weight
    (core/dtw_input.h; weight 0 is the application's default), or on the rates alone."""
    library, queries, normalise, frames, weights, vectors = prepare(takes, held_out)
    labels = [label for _, label, _ in library]
    spread = np.vstack([np.gradient(x, axis=0) for x in frames]).std(0)
    spread[spread < 1e-9] = 1.0

    def dtw_input(x, weight):
        r = np.gradient(x, axis=0) / spread
        return r if weight == "alone" else np.hstack([x, weight * r]) if weight else x

    right = {}
    for _, label, x in queries:
        q = normalise(x)
        best = np.argsort(-psi_all(signature(q), weights, vectors), kind="stable")[:10]
        for weight in (0, 0.5, 1, 2, "alone"):
            nearest = Library([dtw_input(frames[j], weight) for j in best], band)
            cost = nearest.dtw(dtw_input(q, weight)) / (len(q) + nearest.lengths)
            for n in (5, 10):
                name = f"rates-{weight}-{n}"
                right[name] = right.get(name, 0) + (labels[best[int(np.argmin(cost[:n]))]] == label)
    return {name: 100.0 * hits / len(queries) for name, hits in right.items()}


def take_scale(takes, held_out, band):
    """Each channel of a take also scaled by its own spread in the take, softened by a floor of f
    library spreads, × √((1 + f²)/(s² + f²)) (`--normalise centred-scaled`, core/input_normalisation.h),
    for Ψ and for DTW on Ψ's best 5; f = None is `centred` alone."""
    library, queries, normalise, frames, _, _ = prepare(takes, held_out)
    labels = [label for _, label, _ in library]

    def scaled(x, f):
        return x if f is None else x * np.sqrt((1 + f * f) / (x.std(0) ** 2 + f * f))

    right = {}
    for f in (None, 1.0, 1.5, 2.0, 3.0, 4.0):
        inputs = [scaled(x, f) for x in frames]
        signatures = [signature(x) for x in inputs]
        weights = np.array([w for w, _ in signatures])
        vectors = np.array([v for _, v in signatures])
        for _, label, x in queries:
            q = scaled(normalise(x), f)
            best = np.argsort(-psi_all(signature(q), weights, vectors), kind="stable")[:5]
            nearest = Library([inputs[j] for j in best], band)
            cost = nearest.dtw(q) / (len(q) + nearest.lengths)
            for name, take in ((f"psi-f{f}", best[0]), (f"rerank-5-f{f}", best[int(np.argmin(cost))])):
                right[name] = right.get(name, 0) + (labels[take] == label)
    return {name: 100.0 * hits / len(queries) for name, hits in right.items()}


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--data", default=os.path.join(os.path.dirname(__file__), "../../shared/data/auslan-hq"))
    parser.add_argument("--splits", default="1,2,3,4,5,6")
    parser.add_argument("--band", type=float, default=0.1)
    parser.add_argument("--verdict", action="store_true", help="compare verdict scores instead of top-1")
    parser.add_argument("--rate", type=float, default=0.05, help="the verdict's false-accept rate")
    parser.add_argument("--exclude", default="", help="labels left out of the library (--verdict), comma-separated")
    parser.add_argument("--dtw-matches", type=int, default=10, help="how many of Ψ's best DTW's ratio compares (--verdict)")
    parser.add_argument("--regions", action="store_true", help="compare the verdict as two or three tests (with --rate, --exclude)")
    parser.add_argument("--orders", action="store_true", help="compare ways of reordering Ψ's best instead")
    parser.add_argument("--rates", action="store_true", help="compare DTW with rates of change beside the values")
    parser.add_argument("--take-scale", action="store_true", help="compare floors of each take's own channel scale")
    parser.add_argument("--ceiling", action="store_true",
                        help="the most right answers one threshold could accept, chosen in hindsight (with --exclude)")
    args = parser.parse_args()
    takes = load(args.data)
    results = {}
    excluded = set(filter(None, args.exclude.split(",")))
    for s in [int(v) for v in args.splits.split(",")]:
        study = orders if args.orders else rates if args.rates else take_scale if args.take_scale else top1
        if args.ceiling:
            results[s] = ceiling(takes, s, args.band, excluded, args.dtw_matches)
        elif args.verdict or args.regions:
            results[s] = (regions if args.regions else verdict)(takes, s, args.band, args.rate, excluded, args.dtw_matches)
        else:
            results[s] = study(takes, s, args.band)
        print(f"session {s} held out: " + ", ".join(f"{k} {v:.1f}" for k, v in results[s].items()), flush=True)
    tuning = [s for s in results if s != 6]
    if tuning:
        means = {k: sum(results[s][k] for s in tuning) / len(tuning) for k in results[tuning[0]]}
        print("tuning mean (" + ",".join(map(str, tuning)) + "): " +
              ", ".join(f"{k} {v:.2f}" for k, v in means.items()))
        if args.verdict or args.regions or args.orders or args.rates or args.take_scale or args.ceiling:
            return
        chosen = max((k for k in means if k.startswith("rerank")), key=lambda k: means[k])
        print(f"chosen on the tuning splits: {chosen} ({means[chosen]:.2f})")
        if 6 in results:
            print(f"report split (session 6): {chosen} {results[6][chosen]:.1f}, psi {results[6]['psi']:.1f}")


if __name__ == "__main__":
    main()
