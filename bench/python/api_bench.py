"""The formsim Python package against the formsim binary (issue 23's targets; not a test).

    /usr/bin/python3 bench/python/api_bench.py [--build build/release] [--repeat 5]

1. eight_offset stepped by sim.step() once per tick, from Simulation() to save(), against the
   wall time of `formsim run` of the same scenario (target <= 1.5x);
2. the same with sim.run() (target <= 1.05x);
3. sim.poses() of a 1,000-robot swarm (`formsim generate swarm --robots 1000`; target <= 20 us).
Each figure is the median of --repeat; the machine is named in the output.
"""

import argparse
import os
import platform
import statistics
import subprocess
import sys
import tempfile
import time

TOP = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))


def median_time(fn, repeat):
    times = []
    for _ in range(repeat):
        start = time.perf_counter()
        fn()
        times.append(time.perf_counter() - start)
    return statistics.median(times)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--build", default=os.path.join(TOP, "build", "release"))
    parser.add_argument("--repeat", type=int, default=5)
    args = parser.parse_args()
    sys.path.insert(0, os.path.join(args.build, "python"))
    import formsim

    cli = os.path.join(args.build, "src", "cli", "formsim")
    scenario = os.path.join(TOP, "scenarios", "eight_offset.yaml")
    cpu = next((l.split(":", 1)[1].strip() for l in open("/proc/cpuinfo")
                if l.startswith("model name")), platform.processor())
    print(f"machine: {cpu}, {os.cpu_count()} cpu(s); formsim {formsim.__version__}; "
          f"Python {platform.python_version()}; median of {args.repeat}")

    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "run.h5")

        def cli_run():
            subprocess.run([cli, "run", scenario, "-o", out, "--force"], check=True,
                           stdout=subprocess.DEVNULL)

        def py_step():
            sim = formsim.Simulation(scenario)
            while not sim.done:
                sim.step()
            sim.save(out, force=True)

        def py_run():
            sim = formsim.Simulation(scenario)
            sim.run()
            sim.save(out, force=True)

        # The same, each in a Python process of its own: start-up against start-up.
        env = dict(os.environ, PYTHONPATH=os.path.join(args.build, "python"))
        loop = {"step": "while not sim.done:\n    sim.step()", "run": "sim.run()"}

        def py_process(kind):
            code = (f"import formsim\nsim = formsim.Simulation({scenario!r})\n{loop[kind]}\n"
                    f"sim.save({out!r}, force=True)\n")
            return lambda: subprocess.run(["/usr/bin/python3", "-c", code], check=True, env=env)

        probe = formsim.Simulation(scenario)
        ticks = probe.run()
        t_cli = median_time(cli_run, args.repeat)
        t_step = median_time(py_step, args.repeat)
        t_run = median_time(py_run, args.repeat)
        p_step = median_time(py_process("step"), args.repeat)
        p_run = median_time(py_process("run"), args.repeat)
        t_import = median_time(lambda: subprocess.run(
            ["/usr/bin/python3", "-c", "import formsim"], check=True, env=env), args.repeat)
        print(f"eight_offset ({ticks} ticks): formsim run {t_cli:.3f} s (whole process)")
        print("  in this process, Simulation() .. save():")
        print(f"    sim.step() per tick {t_step:.3f} s = {t_step / t_cli:.3f}x (target <= 1.5x); "
              f"{(t_step - t_run) / ticks * 1e9:.0f} ns per step() call over run()")
        print(f"    sim.run()           {t_run:.3f} s = {t_run / t_cli:.3f}x (target <= 1.05x)")
        print(f"  a python3 process each (python3 -c 'import formsim' alone: {t_import:.3f} s):")
        print(f"    sim.step() per tick {p_step:.3f} s = {p_step / t_cli:.3f}x")
        print(f"    sim.run()           {p_run:.3f} s = {p_run / t_cli:.3f}x")

        swarm = os.path.join(tmp, "swarm.yaml")
        subprocess.run([cli, "generate", "swarm", "--robots", "1000", "-o", swarm], check=True,
                       stdout=subprocess.DEVNULL)
        sim = formsim.Simulation(swarm)
        sim.step(10)
        calls = 2000
        per_call = []
        for _ in range(args.repeat):
            start = time.perf_counter()
            for _ in range(calls):
                sim.poses()
            per_call.append((time.perf_counter() - start) / calls)
        print(f"sim.poses(), 1,000 robots: {statistics.median(per_call) * 1e6:.1f} us per call "
              f"(target <= 20 us)")


if __name__ == "__main__":
    main()
