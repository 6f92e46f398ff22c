"""Batched step from Python over a C++ environment (remps.VectorEnv).

    PYTHONPATH=build/python /usr/bin/python3 deploy/python/bench/vector_env_bench.py

For each batch size and thread count: the median over repetitions of the
transitions per second of envs.step(actions) — numpy actions in, numpy
observations, rewards and flags out, ended episodes restarted inside the
call. The actions are drawn beforehand, so the figure is the API's and the
environment's, not numpy's random numbers. Compare with the C++ loop without
Python, build/bench/rollout_benchmark --benchmark_filter=CartPoleRawStep.
"""

import argparse
import statistics
import time

import numpy as np

import remps


def measure(environment, num_envs, threads, steps, repetitions):
    envs = remps.VectorEnv(environment, num_envs=num_envs, seed=1,
                           threads=threads)
    envs.reset()
    actions = np.random.default_rng(0).integers(
        2, size=(steps, num_envs)).astype(np.float64)
    for a in actions[:5]:  # warm caches, pages and the thread team
        envs.step(a)
    rates = []
    for _ in range(repetitions):
        start = time.perf_counter()
        for a in actions:
            envs.step(a)
        rates.append(steps * num_envs / (time.perf_counter() - start))
    return statistics.median(rates), min(rates), max(rates)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--environment", default="cartpole")
    parser.add_argument("--sizes", default="100,1000,10000,100000")
    parser.add_argument("--threads", default="1,2")
    parser.add_argument("--transitions", type=int, default=2_000_000,
                        help="per repetition")
    parser.add_argument("--repetitions", type=int, default=7)
    args = parser.parse_args()
    print("environment,num_envs,threads,median_M_per_s,min_M_per_s,max_M_per_s")
    for size in map(int, args.sizes.split(",")):
        for threads in map(int, args.threads.split(",")):
            steps = max(1, args.transitions // size)
            median, low, high = measure(args.environment, size, threads, steps,
                                        args.repetitions)
            print(f"{args.environment},{size},{threads},{median / 1e6:.2f},"
                  f"{low / 1e6:.2f},{high / 1e6:.2f}", flush=True)


if __name__ == "__main__":
    main()
