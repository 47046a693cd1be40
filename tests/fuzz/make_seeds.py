"""Seed corpora of the text harnesses from the shipped files (scripts/fuzz.sh runs this).

make_seeds.py TOP OUT writes OUT/<harness>/<name> for scenario, experiment, set and map:
- scenario, experiment: every shipped scenario and experiment, the YAML files of tests/data
  (the bad-input cases among them) and the YAML files inlined in the cases.yaml tables;
- set: each shipped scenario flattened into `dotted.key=value` lines (one input per scenario,
  and one per top-level section), and the --set arguments of the cases.yaml tables;
- map: each shipped map YAML (image renamed image.pgm) with a small image after the "#PGM"
  separator line (fuzz_map.cpp), in P5 and P2, and the shipped lab map whole.
"""
import hashlib
import pathlib
import sys

import yaml

SEPARATOR = b"\n#PGM\n"


def put(out, harness, data):
    if isinstance(data, str):
        data = data.encode()
    d = out / harness
    d.mkdir(parents=True, exist_ok=True)
    (d / hashlib.sha1(data).hexdigest()[:16]).write_bytes(data)


def flatten(node, prefix=""):
    if isinstance(node, dict):
        for k, v in node.items():
            yield from flatten(v, f"{prefix}{k}.")
    else:
        yield f"{prefix[:-1]}={yaml.safe_dump(node, default_flow_style=True).strip().removesuffix('...').strip()}"


def pgm(width, height, ascii_):
    cells = [0 if r in (0, height - 1) or c in (0, width - 1) or (r == 3 and c == 4) else 254
             for r in range(height) for c in range(width)]
    if ascii_:
        return f"P2\n# fuzz seed\n{width} {height}\n255\n".encode() + " ".join(map(str, cells)).encode() + b"\n"
    return f"P5\n{width} {height}\n255\n".encode() + bytes(cells)


def main():
    top, out = pathlib.Path(sys.argv[1]), pathlib.Path(sys.argv[2])
    scenarios = sorted((top / "scenarios").glob("*.yaml"))
    experiments = sorted((top / "experiments").glob("*.yaml"))
    data = sorted(p for p in (top / "tests/data").rglob("*.yaml") if p.name != "cases.yaml")
    inlined, set_args = [], []
    for table in sorted((top / "tests/data").rglob("cases.yaml")):
        for case in yaml.safe_load(table.read_text()) or []:
            for name, text in (case.get("files") or {}).items():
                if name.endswith(".yaml") and isinstance(text, str):
                    inlined.append(text)
            args = [str(a) for a in case.get("args") or []]
            set_args += [args[i + 1] for i, a in enumerate(args[:-1]) if a == "--set"]
    for p in scenarios + data:
        put(out, "scenario", p.read_bytes())
    for p in experiments + data:
        put(out, "experiment", p.read_bytes())
    for text in inlined:
        put(out, "scenario", text)
        put(out, "experiment", text)

    for p in scenarios:
        tree = yaml.safe_load(p.read_text())
        put(out, "set", "\n".join(flatten(tree)) + "\n")
        for key, value in tree.items():
            put(out, "set", "\n".join(flatten({key: value})) + "\n")
    if set_args:
        put(out, "set", "\n".join(set_args) + "\n")

    small = [pgm(10, 8, False), pgm(10, 8, True)]
    for p in sorted((top / "scenarios/maps").glob("*.yaml")) + sorted((top / "tests/data/maps").glob("*.yaml")):
        meta = yaml.safe_load(p.read_text())
        if not isinstance(meta, dict) or "image" not in meta:
            continue  # not a ROS map: an office's route (make_office_map.py) sits beside it
        image_name = str(meta["image"])
        image_file = p.parent / image_name
        meta["image"] = "image.pgm"
        text = yaml.safe_dump(meta, sort_keys=False).encode()
        for image in small:
            put(out, "map", text + SEPARATOR + image)
        put(out, "map", p.read_bytes().replace(image_name.encode(), b"image.pgm"))
        # The shipped images whole, where small enough to be a seed (the 1 MB offices are not).
        if p.parent.name == "maps" and p.parent.parent.name == "scenarios" and image_file.stat().st_size < 200_000:
            put(out, "map", text + SEPARATOR + image_file.read_bytes())


if __name__ == "__main__":
    main()
