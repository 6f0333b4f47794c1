#!/usr/bin/python3
"""Instruction count of the pair loop as compiled (docs/performance-history.md, roofline note).

Disassembles one clone of the cluster pair loop in the tribosph binary (objdump), takes its
innermost loops (a body between a backward branch and its target that holds no other loop)
with a vector FMA — one per kind of list entry: the single vectors, the packed ones, the
partial clusters; the state pass, which takes its entries in blocks, has two per kind, the
kernels of a block (the loop with the division) and their terms, which together are one
vector — and counts their instructions by kind, the smallest `--loops` of them.

  bench/loop_instructions.py                      # build/tribosph, AVX-512 clone, accelerations pass
  bench/loop_instructions.py --pass state --clone avx2
  bench/loop_instructions.py --function 'cluster_rates_of<(tribosph::sph::RatePass)0, true, false>'
"""
import argparse
import collections
import re
import subprocess
import sys

FMA = re.compile(r"^vf(n?)m(add|sub)\d{3}[ps]d$")


def symbol_range(binary, function, clone):
    """Start and end address of the symbol `function ... [clone .clone]`."""
    out = subprocess.run(["nm", "-C", "-S", binary], capture_output=True, text=True,
                         check=True).stdout
    for line in out.splitlines():
        parts = line.split(maxsplit=3)
        if len(parts) == 4 and function in parts[3] and parts[3].endswith(f"[clone .{clone}]"):
            start, size = int(parts[0], 16), int(parts[1], 16)
            return start, start + size
    sys.exit(f"loop_instructions: no symbol with {function!r} [clone .{clone}] in {binary}")


def disassemble(binary, start, end):
    """[(address, mnemonic, operands)] of the range."""
    out = subprocess.run(["objdump", "-d", "--no-show-raw-insn", f"--start-address={start}",
                          f"--stop-address={end}", binary], capture_output=True, text=True,
                         check=True).stdout
    code = []
    for line in out.splitlines():
        m = re.match(r"^\s*([0-9a-f]+):\s+(\S+)\s*(.*)$", line)
        if m:
            code.append((int(m.group(1), 16), m.group(2), m.group(3)))
    return code


def kind(mnemonic, operands):
    if not mnemonic.startswith("v"):
        return "scalar (integer, address, loop)"
    if mnemonic.startswith(("vmov", "vbroadcast")):
        if "(%rsp)" in operands:
            return "vector load/store on the stack" if "zmm" in operands or "ymm" in operands \
                else "scalar move"
        if mnemonic.startswith("vbroadcast"):
            return "broadcast"
        return "vector move"
    if mnemonic.endswith(("sd", "ss")):  # one element, not the lanes
        return "FP: other (logic, integer, scalar)"
    if FMA.match(mnemonic):
        return "FP: FMA"
    for prefix, name in (("vmul", "FP: multiply"), ("vadd", "FP: add/subtract"),
                         ("vsub", "FP: add/subtract"), ("vdiv", "FP: divide"),
                         ("vcmp", "FP: compare")):
        if mnemonic.startswith(prefix):
            return name
    return "FP: other (logic, integer, scalar)"


PASSES = {"all": 0, "state": 1, "state_and_start_bracket": 2, "accelerations": 3}


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--bin", default="build/tribosph")
    p.add_argument("--pass", dest="rate_pass", default="accelerations", choices=PASSES,
                   help="the sph::RatePass whose loop to count (default accelerations)")
    p.add_argument("--function", help="the symbol instead (its demangled name, without the clone)")
    p.add_argument("--clone", default="avx512f", help="default, avx2 or avx512f")
    p.add_argument("--loops", type=int, default=2, help="how many loops to print (default 2)")
    a = p.parse_args()
    function = a.function or \
        f"cluster_rates_of<(tribosph::sph::RatePass){PASSES[a.rate_pass]}, false, false>"
    code = disassemble(a.bin, *symbol_range(a.bin, function, a.clone))
    loops = []
    for i, (address, mnemonic, operands) in enumerate(code):
        target = re.match(r"^([0-9a-f]+)\b", operands)
        if mnemonic.startswith("j") and target and int(target.group(1), 16) < address:
            first = next(k for k, c in enumerate(code) if c[0] == int(target.group(1), 16))
            loops.append((first, i))
    innermost = [(f, l) for f, l in loops
                 if not any(f <= g and m <= l and (g, m) != (f, l) for g, m in loops)]
    bodies = [code[f:l + 1] for f, l in innermost]
    bodies = [b for b in bodies if any(kind(m, o) == "FP: FMA" for _, m, o in b)]
    if not bodies:
        sys.exit("loop_instructions: no innermost loop with an FMA found")
    bodies.sort(key=len)
    for body in bodies[:a.loops]:
        kinds = collections.Counter(kind(m, o) for _, m, o in body)
        fp = sum(n for k, n in kinds.items() if k.startswith("FP"))
        print(f"{function} [clone .{a.clone}]: loop {body[0][0]:#x}-{body[-1][0]:#x}, "
              f"{len(body)} instructions, {fp} floating-point, "
              f"{sum('1to8' in o for _, _, o in body)} with a broadcast memory operand")
        for k, n in sorted(kinds.items()):
            print(f"  {n:4d}  {k}")
        flops = 2 * kinds["FP: FMA"] + kinds["FP: multiply"] + kinds["FP: add/subtract"] + \
            kinds["FP: divide"]
        print(f"flops per lane (an FMA as 2): {flops}")


if __name__ == "__main__":
    main()
