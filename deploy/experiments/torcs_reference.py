"""Tables comparing the racing simulator with real TORCS (torcs_reference.sh).

    python3 deploy/experiments/torcs_reference.py DATA_DIR [--sim=PREFIX] TRACK...

PREFIX names the simulator's files, DATA_DIR/TRACK_PREFIX_{sweep,random}.csv
(default "sim": the racing-line driver; "sim_centreline": the centreline one).

Per track: for each setup parameter the lap time at 0 and at 1 (the others at
0.5) on each side and whether the two move the same way; over the random
setups the Spearman rank correlation of the lap times (setups both sides
completed), and the best setup each side finds with its rank on the other.
"""

import csv
import os
import sys

import numpy as np

NAMES = ["rear_wing", "front_wing", "brake_repartition", "front_antiroll_bar",
         "rear_antiroll_bar", "front_brake_disk", "rear_brake_disk"]


def rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def number(text):
    return float(text) if text not in ("", None) else np.nan


def ranks(x):
    order = np.argsort(x, kind="stable")
    r = np.empty(len(x))
    r[order] = np.arange(1, len(x) + 1)
    # Ties share their mean rank.
    for value in np.unique(x):
        tied = x == value
        r[tied] = r[tied].mean()
    return r


def spearman(a, b):
    ra, rb = ranks(a), ranks(b)
    ra -= ra.mean()
    rb -= rb.mean()
    return float((ra * rb).sum() / np.sqrt((ra * ra).sum() * (rb * rb).sum()))


def sweep_table(track, data, sim_prefix):
    torcs_rows = rows(os.path.join(data, f"{track}_torcs_sweep.csv"))
    torcs = {(int(r["parameter"]), float(r["value"])): number(r["time_s"])
             for r in torcs_rows}
    crashes = [(int(r["parameter"]), float(r["value"])) for r in torcs_rows
               if r["error"]]
    sim = {(int(r["parameter"]), float(r["value"])): number(r["lap_time_s"])
           for r in rows(os.path.join(data, f"{track}_{sim_prefix}_sweep.csv"))}
    print(f"\n**{track}: one parameter at a time** (lap time in s at ω_k = 0, "
          f"0.5, 1; the others at 0.5; — : lap not completed)\n")
    print("| parameter | TORCS 0 / 0.5 / 1 | simulator 0 / 0.5 / 1 | "
          "TORCS Δ(1−0) | simulator Δ(1−0) | same direction |")
    print("|---|---|---|---|---|---|")
    agree = 0
    counted = 0
    for k, name in enumerate(NAMES):
        t = [torcs.get((k, v), np.nan) for v in (0.0, 0.5, 1.0)]
        s = [sim.get((k, v), np.nan) for v in (0.0, 0.5, 1.0)]
        fmt = lambda xs: " / ".join("—" if np.isnan(x) else f"{x:.2f}" for x in xs)
        dt, ds = t[2] - t[0], s[2] - s[0]
        same = ""
        if not (np.isnan(dt) or np.isnan(ds)):
            counted += 1
            same = "yes" if np.sign(dt) == np.sign(ds) else "no"
            agree += same == "yes"
        show = lambda d: "—" if np.isnan(d) else f"{d:+.2f}"
        print(f"| {name} | {fmt(t)} | {fmt(s)} | {show(dt)} | {show(ds)} | "
              f"{same or '—'} |")
    print(f"\nSame direction on {agree} of {counted} parameters that both sides "
          f"completed at 0 and at 1." +
          (f" TORCS crashed (segmentation fault) at {crashes}."
           if crashes else ""))
    return agree, counted


def random_table(track, data, sim_prefix):
    torcs = rows(os.path.join(data, f"{track}_torcs_random.csv"))
    sim = rows(os.path.join(data, f"{track}_{sim_prefix}_random.csv"))
    t = np.array([number(r["time_s"]) for r in torcs])
    s = np.array([number(r["lap_time_s"]) for r in sim])
    both = ~np.isnan(t) & ~np.isnan(s)
    crashed = sum(1 for r in torcs if r["error"])
    print(f"\n**{track}: {len(t)} random setups** — TORCS completed "
          f"{int((~np.isnan(t)).sum())} (and crashed on {crashed}), the "
          f"simulator {int((~np.isnan(s)).sum())}, both {int(both.sum())}.")
    rho = np.nan
    if both.sum() >= 3:
        rho = spearman(t[both], s[both])
        print(f"Spearman rank correlation of the lap times over those: "
              f"**{rho:+.2f}**.")
        idx = np.flatnonzero(both)
        bt, bs = idx[np.argmin(t[both])], idx[np.argmin(s[both])]
        rank_in = lambda x, i: int((x[both] < x[i]).sum()) + 1
        omega = lambda i: "(" + ", ".join(f"{float(torcs[i][f'omega_{k}']):.2f}"
                                          for k in range(7)) + ")"
        print(f"TORCS's best: setup {bt} {omega(bt)}, {t[bt]:.2f} s; the "
              f"simulator ranks it {rank_in(s, bt)} of {both.sum()}. The "
              f"simulator's best: setup {bs} {omega(bs)}, {s[bs]:.2f} s; TORCS "
              f"ranks it {rank_in(t, bs)} of {both.sum()}.")
    return rho, int((~np.isnan(s)).sum()), int(both.sum())


VALUES = (0.0, 0.25, 0.5, 0.75, 1.0)


def responses(path, column):
    """{k: lap time at VALUES} for the parameters with a time at every value."""
    table = {}
    for r in rows(path):
        table[(int(r["parameter"]), float(r["value"]))] = number(r[column])
    out = {}
    for k in range(len(NAMES)):
        times = np.array([table.get((k, v), np.nan) for v in VALUES])
        if not np.isnan(times).any():
            out[k] = times / times[VALUES.index(0.5)]
    return out


def substitution_table(track, data, sim_prefix):
    """What keeps the rankings apart, parameter by parameter.

    Over the random setups both sides completed, the simulator's lap time with
    its own one-at-a-time response to parameter k swapped for TORCS's (each a
    factor relative to the lap at 0.5, interpolated linearly between the swept
    values): if the Spearman correlation with TORCS rises, parameter k is part
    of what separates them. "TORCS's own sweeps" predicts each random lap from
    TORCS's one-at-a-time responses alone (their product): how far TORCS's
    ranking is explained parameter by parameter at all; "the simulator's own
    sweeps" does the same for the simulator's laps.
    """
    t_resp = responses(os.path.join(data, f"{track}_torcs_sweep.csv"), "time_s")
    s_resp = responses(os.path.join(data, f"{track}_{sim_prefix}_sweep.csv"),
                       "lap_time_s")
    torcs = rows(os.path.join(data, f"{track}_torcs_random.csv"))
    sim = rows(os.path.join(data, f"{track}_{sim_prefix}_random.csv"))
    t = np.array([number(r["time_s"]) for r in torcs])
    s = np.array([number(r["lap_time_s"]) for r in sim])
    omega = np.array([[float(r[f"omega_{k}"]) for k in range(7)] for r in torcs])
    both = ~np.isnan(t) & ~np.isnan(s)
    if both.sum() < 3:
        return {}
    def factor(resp, k):
        return np.interp(omega[:, k], VALUES, resp[k])

    def swapped(laps, k):
        return laps * factor(t_resp, k) / factor(s_resp, k)

    def separable(resp):
        return np.prod([factor(resp, k) for k in range(len(NAMES))], axis=0)

    result = {"none": spearman(t[both], s[both])}
    for k in range(len(NAMES)):
        if k in t_resp and k in s_resp:
            result[NAMES[k]] = spearman(t[both], swapped(s, k)[both])
    # Greedily, the parameters whose swaps together raise it most, in order.
    chosen, current, path = [], s.copy(), []
    while result["none"] < 0.7:
        best = None
        for k in range(len(NAMES)):
            if k in chosen or k not in t_resp or k not in s_resp:
                continue
            trial = swapped(current, k)
            rho = spearman(t[both], trial[both])
            if best is None or rho > best[0]:
                best = (rho, k, trial)
        if best is None:
            break
        chosen.append(best[1])
        current = best[2]
        path.append(f"{NAMES[best[1]]} {best[0]:+.2f}")
        if best[0] >= 0.7:
            break
    result["greedy"] = ", ".join(path)
    if len(t_resp) == len(NAMES):
        result["TORCS's own sweeps"] = spearman(t[both], separable(t_resp)[both])
    if len(s_resp) == len(NAMES):
        result["the simulator's own sweeps"] = spearman(s[both],
                                                        separable(s_resp)[both])
    return result


def main():
    data, args = sys.argv[1], sys.argv[2:]
    sim_prefix = "sim"
    if args and args[0].startswith("--sim="):
        sim_prefix = args.pop(0)[len("--sim="):]
    summary, swaps = [], {}
    for track in args:
        agree, counted = sweep_table(track, data, sim_prefix)
        rho, completed, both = random_table(track, data, sim_prefix)
        summary.append((track, rho, completed, both, agree, counted))
        swaps[track] = substitution_table(track, data, sim_prefix)
    print(f"\n**Summary ({sim_prefix})**\n")
    print("| track | Spearman, random setups | simulator completed | both "
          "completed | same direction |")
    print("|---|---|---|---|---|")
    for track, rho, completed, both, agree, counted in summary:
        shown = "—" if np.isnan(rho) else f"{rho:+.2f}"
        print(f"| {track} | {shown} | {completed} | {both} | {agree} of "
              f"{counted} |")
    print(f"\n**Spearman over the random setups with one parameter's response "
          f"swapped for TORCS's ({sim_prefix})** (— : a sweep lacks a lap)\n")
    columns = ["none"] + NAMES + ["TORCS's own sweeps", "the simulator's own sweeps"]
    print("| track | " + " | ".join(columns) + " |")
    print("|---|" + "---|" * len(columns))
    for track in args:
        cells = [f"{swaps[track][c]:+.2f}" if c in swaps[track] else "—"
                 for c in columns]
        print(f"| {track} | " + " | ".join(cells) + " |")
    print("\nSwapped together, greedily (each step the parameter that raises the "
          "correlation most, until 0.7):\n")
    for track in args:
        print(f"- {track}: {swaps[track].get('greedy') or '(already 0.7 or more)'}")


if __name__ == "__main__":
    main()
