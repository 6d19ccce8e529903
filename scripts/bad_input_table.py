#!/usr/bin/env python3
"""Issue 21's bad-input table: runs every case below against the rbfnav
program and writes docs/bad_inputs.md with what a user gets (exit status and
message). Every case must exit 1 with one line on stderr; a case that does
not fails the script (exit 1), so the table cannot claim what the program
does not do. With --check it writes nothing and fails if the table in the
repository differs from what the program prints now (a test runs it so).

With --memory-limit-mb N each case runs with at most N MB of address space
(RLIMIT_AS; not under a sanitizer, whose shadow memory needs far more): a
reader that allocates what a header declares before the file backs it then
fails on bad_alloc, and its message no longer matches the table.

  usage: scripts/bad_input_table.py RBFNAV_BINARY [--check] [--out FILE] [--memory-limit-mb N]
"""
import json
import os
import resource
import shutil
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

ROW = "........\n"
def movingai(h, w, rows):
    return f"type octile\nheight {h}\nwidth {w}\nmap\n" + "".join(r + "\n" for r in rows)

GOOD_MAI = movingai(4, 8, ["........", ".@@.....", "........", "........"])
PGM_HEADER_ONLY = b"P5\n100000000 100000000\n255\n" + bytes(64)
ROS_YAML = "image: {img}\nresolution: {res}\norigin: [0.0, 0.0, 0.0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n"
PGM_SMALL = b"P5\n8 8\n255\n" + bytes([254] * 64)

# (group, what is wrong, files to create {name: text or bytes}, arguments)
# Arguments are split on spaces; DIR is the case's own folder.
# A finished sweep's definition as rbfnav writes it (seeds 2-3).
SWEEP_2_3 = """{
  "format": "rbfnav-sweep",
  "version": 1,
  "map": "env1",
  "preset": "default",
  "sets": [],
  "epochs": 1,
  "seeds": [
    2,
    3
  ],
  "grid": [],
  "eval_seed": 1000
}
"""

CASES = [
    ("maps", "a text map with an unknown directive", {"m.map": "name m\nbounds 0 0 10 10\ntarget 5 5\nwall 1 1 2 2\n"}, "eval --policy potential_field --map DIR/m.map"),
    ("maps", "a text map's bounds with three numbers", {"m.map": "name m\nbounds 0 0 10\ntarget 5 5\n"}, "eval --policy potential_field --map DIR/m.map"),
    ("maps", "a text map's target inside an obstacle", {"m.map": "name m\nbounds 0 0 10 10\ntarget 5 5\nrect 4 4 6 6\n"}, "eval --policy potential_field --map DIR/m.map"),
    ("maps", "a polygon of two vertices", {"m.map": "name m\nbounds 0 0 10 10\ntarget 5 5\npolygon 1 1 2 2\n"}, "eval --policy potential_field --map DIR/m.map"),
    ("maps", "a text map without a target", {"m.map": "name m\nbounds 0 0 10 10\n"}, "eval --policy potential_field --map DIR/m.map"),
    ("maps", "a map file that does not exist", {}, "eval --policy potential_field --map DIR/none.map"),
    ("maps", "a MovingAI map whose height is not a number", {"g.map": GOOD_MAI.replace("height 4", "height four")}, "eval --policy potential_field --map DIR/g.map"),
    ("maps", "a MovingAI map with a short row", {"g.map": movingai(4, 8, ["........", ".@@..", "........", "........"])}, "eval --policy potential_field --map DIR/g.map"),
    ("maps", "a MovingAI map with an unknown terrain character", {"g.map": movingai(4, 8, ["........", ".@@..X..", "........", "........"])}, "eval --policy potential_field --map DIR/g.map"),
    ("maps", "a MovingAI map declaring 100000 x 100000 cells in 50 bytes", {"g.map": "type octile\nheight 100000\nwidth 100000\nmap\n" + ROW}, "eval --policy potential_field --map DIR/g.map"),
    ("maps", "a scenario line with too few columns", {"g.map": GOOD_MAI, "g.map.scen": "version 1\n0\tg.map\t8\t4\t0\t0\n"}, "bench-map --map DIR/g.map --scen DIR/g.map.scen --epochs 1 --goals 1 --quiet"),
    ("maps", "a scenario goal outside its map", {"g.map": GOOD_MAI, "g.map.scen": "version 1\n0\tg.map\t8\t4\t0\t0\t70\t3\t70.0\n"}, "bench-map --map DIR/g.map --scen DIR/g.map.scen --epochs 1 --goals 1 --quiet"),
    ("maps", "a ROS map with a negative resolution", {"r.yaml": ROS_YAML.format(img="r.pgm", res="-0.05"), "r.pgm": PGM_SMALL}, "eval --policy potential_field --map DIR/r.yaml"),
    ("maps", "a ROS map whose image is missing", {"r.yaml": ROS_YAML.format(img="gone.pgm", res="0.05")}, "eval --policy potential_field --map DIR/r.yaml"),
    ("maps", "a ROS map naming a key twice", {"r.yaml": ROS_YAML.format(img="r.pgm", res="0.05") + "resolution: 0.1\n", "r.pgm": PGM_SMALL}, "eval --policy potential_field --map DIR/r.yaml"),
    ("maps", "a PGM declaring 10^16 pixels in a 90-byte file", {"r.yaml": ROS_YAML.format(img="r.pgm", res="0.05"), "r.pgm": PGM_HEADER_ONLY}, "eval --policy potential_field --map DIR/r.yaml"),
    ("maps", "a PNG cut short", {"r.yaml": ROS_YAML.format(img="r.png", res="0.05"), "r.png": b"\x89PNG\r\n\x1a\n\x00\x00\x00\rIHDR\x00\x00"}, "eval --policy potential_field --map DIR/r.yaml"),
    ("options", "a value out of range", {}, "train --map env1 --epochs 1 --set learner.eta=7 --out DIR/o"),
    ("options", "an unknown key", {}, "train --map env1 --epochs 1 --set learner.etaa=0.1 --out DIR/o"),
    ("options", "a --set without =", {}, "train --map env1 --epochs 1 --set learner.gamma --out DIR/o"),
    ("options", "a sensor range of 0", {}, "train --map env1 --epochs 1 --set sensor.range=0 --out DIR/o"),
    ("options", "no beams", {}, "train --map env1 --epochs 1 --set sensor.beams=0 --out DIR/o"),
    ("options", "a lattice too coarse for any cutoff (it hung)", {}, "train --map env1 --epochs 1 --set network.lattice_spacing=16 --out DIR/o"),
    ("options", "a huge negative width (it hung)", {}, "train --map env1 --epochs 1 --set network.sigma_negative=1e300 --out DIR/o"),
    ("options", "100000 candidates", {}, "train --map env1 --epochs 1 --set learner.candidates=100000 --out DIR/o"),
    ("options", "a value grid of one point", {}, "train --map env1 --epochs 1 --set output.value_grid_points=1 --out DIR/o"),
    ("options", "a preset that does not exist", {}, "train --map env1 --epochs 1 --preset fast --out DIR/o"),
    ("flags", "--epochs nan", {}, "train --map env1 --epochs nan --out DIR/o"),
    ("flags", "--epochs past int", {}, "train --map env1 --epochs 2147483648 --out DIR/o"),
    ("flags", "a negative seed", {}, "train --map env1 --epochs 1 --seed -1 --out DIR/o"),
    ("flags", "a seed past 64 bits (it was clamped)", {}, "train --map env1 --epochs 1 --seed 18446744073709551616 --out DIR/o"),
    ("flags", "--goals 0", {}, "bench-map --map env1 --goals 0 --epochs 1"),
    ("flags", "an empty --out (it wrote elsewhere)", {}, ["train", "--map", "env1", "--epochs", "1", "--out", ""]),
    ("flags", "a --set value holding a newline (quoted on one line)", {}, ["train", "--map", "env1", "--epochs", "1", "--set", "learner.eta=0.1\nx", "--out", "DIR/o"]),
    ("flags", "an unknown flag", {}, "train --map env1 --epochs 1 --epoch 3 --out DIR/o"),
    ("experiment files", "an unknown key", {"e.yaml": "map: env1\nlearner:\n  etaa: 0.1\n"}, "train --config DIR/e.yaml --out DIR/o"),
    ("experiment files", "a key given twice (the last won)", {"e.yaml": "map: env1\nlearner:\n  eta: 0.1\n  eta: 0.2\n"}, "train --config DIR/e.yaml --out DIR/o"),
    ("experiment files", "not YAML", {"e.yaml": "map: env1\nlearner: [eta: 0.1\n"}, "train --config DIR/e.yaml --out DIR/o"),
    ("experiment files", "a folder given as the file", {"d/x": ""}, "train --config DIR/d --out DIR/o"),
    ("sweeps", "seeds in the wrong order", {}, "sweep --map env1 --epochs 1 --seeds 5-1 --out DIR/s"),
    ("sweeps", "10^8 seeds (it filled the memory)", {}, "sweep --map env1 --epochs 1 --seeds 1-100000000 --out DIR/s"),
    ("sweeps", "a sweep.json whose seeds hold 1e308", {"s/sweep.json": '{"format": "rbfnav-sweep", "version": 1, "map": "env1", "preset": "default", "sets": [], "epochs": 1, "seeds": [1e308], "grid": [], "eval_seed": 1000}'}, "sweep --resume DIR/s"),
    ("sweeps", "a sweep.json whose version is 1.7e24 (cast undefined; found by fuzzing)", {"s/sweep.json": '{"format": "rbfnav-sweep", "version": 17e23, "map": "env1", "preset": "default", "sets": [], "epochs": 1, "seeds": [1], "grid": [], "eval_seed": 1000}'}, "sweep --resume DIR/s"),
    ("sweeps", "--resume with --seeds that leave out one of the folder's", {"s/sweep.json": SWEEP_2_3}, "sweep --resume DIR/s --seeds 3-5"),
    ("sweeps", "--resume with a flag that would change the sweep", {"s/sweep.json": SWEEP_2_3}, "sweep --resume DIR/s --epochs 3"),
    ("sweeps", "an empty grid axis", {}, "sweep --map env1 --epochs 1 --grid learner.eta= --out DIR/s"),
    ("sweeps", "--out at a training run (it mixed them)", {"t/config.yaml": "map: env1\n", "t/model.json": "{}"}, "sweep --map env1 --epochs 1 --out DIR/t"),
    ("runs", "train --out into a non-empty folder", {"t/notes.txt": "mine"}, "train --map env1 --epochs 1 --out DIR/t"),
    ("runs", "eval --model of a folder without a model", {"t/notes.txt": "mine"}, "eval --model DIR/t"),
    ("runs", "a model.bin whose checksum does not match", "TRAINED:model.bin", "eval --model DIR/t"),
    ("runs", "a model.json that is not JSON", "TRAINED:model.json", "eval --model DIR/t"),
    ("runs", "a model of 0 neurons, its empty model.bin's checksum matching (memcpy from null)", "TRAINED:model.json/empty", "eval --model DIR/t"),
    ("runs", "a model.json parameter of 1e308", "TRAINED:model.json/lattice", "eval --model DIR/t"),
    ("runs", "render of a metrics.csv holding 1.8e20", "TRAINED:metrics.csv", "render DIR/t"),
    ("runs", "train --resume of a finished run", "TRAINED:", "train --resume DIR/t --no-figures"),
    ("runs", "train --resume of a folder without a checkpoint", {"t/config.yaml": "map: env1\n"}, "train --resume DIR/t"),
]


def damage(run, name):
    p = os.path.join(run, name)
    if name == "model.bin":
        b = bytearray(open(p, "rb").read()); b[10] ^= 0x10; open(p, "wb").write(bytes(b))
    elif name == "model.json":
        open(p, "w").write('{"format": "rbfnav-model", "version": ')
    elif name in ("model.json/empty", "model.json/lattice"):
        p = os.path.join(run, "model.json")
        j = json.load(open(p))
        if name.endswith("empty"):
            j["neurons"], j["values_fnv1a64"] = 0, "cbf29ce484222325"  # FNV-1a of no bytes
            open(os.path.join(run, "model.bin"), "wb").close()
        else:
            j["parameters"]["network.lattice_spacing"] = "1e308"
        json.dump(j, open(p, "w"))
    elif name == "metrics.csv":
        lines = open(p).read().splitlines()
        cells = lines[1].split(","); cells[1] = "1.8e20"; lines[1] = ",".join(cells)
        open(p, "w").write("\n".join(lines) + "\n")


def run_case(binary, files, args, trained, limit_mb=None):
    d = tempfile.mkdtemp(prefix="rbfnav_bad_")
    try:
        if isinstance(files, str):  # a trained run, one file damaged
            shutil.copytree(trained, os.path.join(d, "t"))
            if files.split(":", 1)[1]:
                damage(os.path.join(d, "t"), files.split(":", 1)[1])
        else:
            for name, content in files.items():
                p = os.path.join(d, name)
                os.makedirs(os.path.dirname(p), exist_ok=True)
                with open(p, "wb") as f:
                    f.write(content if isinstance(content, bytes) else content.encode())
        argv = [a.replace("DIR", d) for a in (args.split(" ") if isinstance(args, str) else args)]
        t0 = time.monotonic()
        def limit():
            if limit_mb:
                resource.setrlimit(resource.RLIMIT_AS, (limit_mb << 20, limit_mb << 20))
        r = subprocess.run([binary] + argv, cwd=d, capture_output=True, text=True, timeout=60, preexec_fn=limit)
        seconds = time.monotonic() - t0
        err = r.stderr.replace(d, "DIR").replace(ROOT, "SRC").rstrip("\n")
        return r.returncode, err, seconds
    finally:
        shutil.rmtree(d, ignore_errors=True)


def main():
    if len(sys.argv) < 2:
        print(__doc__, file=sys.stderr)
        return 2
    binary = os.path.abspath(sys.argv[1])
    check = "--check" in sys.argv
    out = os.path.join(ROOT, "docs", "bad_inputs.md")
    if "--out" in sys.argv:
        out = sys.argv[sys.argv.index("--out") + 1]
    limit_mb = int(sys.argv[sys.argv.index("--memory-limit-mb") + 1]) if "--memory-limit-mb" in sys.argv else None
    trained = tempfile.mkdtemp(prefix="rbfnav_bad_run_")
    subprocess.run([binary, "train", "--map", "env1", "--epochs", "2", "--quiet", "--no-figures", "--out",
                    os.path.join(trained, "t")], check=True, capture_output=True)
    rows, broken, times = [], [], []
    for group, what, files, args in CASES:
        code, err, seconds = run_case(binary, files, args, os.path.join(trained, "t"), limit_mb)
        times.append((seconds, what))
        shown = " ".join(args) if isinstance(args, list) else args
        if isinstance(args, list):
            shown = " ".join(("'" + a.replace("\n", "\\n") + "'" if "\n" in a else a) if a else "''" for a in args)
        ok = code == 1 and err != "" and "\n" not in err
        if not ok:
            broken.append(f"{what}: exit {code}, stderr {err!r}")
        rows.append(f"| {group} | {what} | `rbfnav {shown}` | {code} | {err.replace('|', '&#124;')} |")
    shutil.rmtree(trained, ignore_errors=True)
    text = ("# What bad input gets\n\n"
            "Generated by `scripts/bad_input_table.py build/apps/rbfnav` (a test checks that it still\n"
            "matches): each case runs the program on a bad file or flag, in a fresh folder (DIR;\n"
            "SRC is the source tree). Every one exits 1 with one line on stderr that names the\n"
            f"file, key or flag and what is wrong. {len(CASES)} cases.\n\n"
            "| input | what is wrong | command | exit | message |\n|---|---|---|---|---|\n" + "\n".join(rows) + "\n")
    # Wall-clock times vary with the machine: reported, not part of the table.
    times.sort()
    print(f"bad_input_table: {len(times)} cases, median {times[len(times) // 2][0]:.2f} s, "
          f"slowest {times[-1][0]:.2f} s ({times[-1][1]})")
    for b in broken:
        print("bad_input_table: not one line with exit 1: " + b, file=sys.stderr)
    if check:
        old = open(out).read() if os.path.exists(out) else ""
        if old != text:
            print(f"bad_input_table: {out} differs from what the program prints now: rerun the script", file=sys.stderr)
            return 1
        return 1 if broken else 0
    tmp = out + ".tmp-" + str(os.getpid())
    open(tmp, "w").write(text)
    os.replace(tmp, out)
    return 1 if broken else 0


if __name__ == "__main__":
    sys.exit(main())
