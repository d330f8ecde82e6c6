#!/usr/bin/env python3
"""Executed stack accesses that store-to-load forwarding cannot serve (docs/performance.md,
round 13).

A load that reads what a store has just written takes the value from the store buffer only
where it lies within that one store. A Vec3<double> passed or copied by value is often
written with three 8-byte stores and read back with a 16-byte load (movdqa, movups, ...), or
a float triple is packed into registers through memory with loads straddling two stores:
such a load waits until the stores retire, ~10-15 cycles, on the path to everything after
it. Instruction counts do not show it (round 13 removed 17 ns of a 58 ns set-up and sample
and ~5 instructions).

This reads a callgrind profile taken with --dump-instr=yes and the binary's disassembly
(objdump -dl, for file:line), and lists per executed instruction, with its count per
iteration:
  - 16-byte moves to or from the stack (the copies that may straddle 8-byte stores);
  - stack loads that overlap earlier stores of the same function without lying within one
    of them (the straddling loads themselves; a heuristic: it ignores the order of the
    accesses and frame-pointer changes).

    valgrind --tool=callgrind --dump-instr=yes --instr-atstart=no \\
        --callgrind-out-file=cg.out build/bench/nusselt_bench_profile run hybrid mix float 4000
    objdump -dl --no-show-raw-insn -C build/bench/nusselt_bench_profile > prof.asm
    tools/forwarding_scan.py cg.out prof.asm 4000

Build with -g for file:line (the default Release build has none: functions only).
"""
import collections
import re
import sys

MOVES16 = ("movdqa", "movdqu", "movups", "movaps", "movapd", "movupd")
WIDTH = {
    "movsd": 8, "movq": 8, "cvtsd2ss": 8, "mulsd": 8, "addsd": 8, "subsd": 8, "divsd": 8,
    "comisd": 8, "ucomisd": 8, "sqrtsd": 8, "maxsd": 8, "minsd": 8,
    "movss": 4, "movl": 4, "movd": 4, "cvtss2sd": 4, "mulss": 4, "addss": 4, "subss": 4,
    "comiss": 4, "ucomiss": 4, "movb": 1, "movzbl": 1, "cmpb": 1,
}


def executed(profile):
    """Instruction address -> executions, from a callgrind profile with instr positions."""
    counts = collections.Counter()
    address, after_call = 0, False
    for line in open(profile):
        if line.startswith("calls="):
            after_call = True  # the next cost line is the call's inclusive cost
            continue
        m = re.match(r"^(0x[0-9a-f]+|\+\d+|-\d+|\*)\s+\S+\s+(\d+)", line)
        if not m:
            continue
        a = m.group(1)
        if a.startswith("0x"):
            address = int(a, 16)
        elif a[0] in "+-":
            address += int(a)
        if after_call:
            after_call = False
            continue
        counts[address] += int(m.group(2))
    return counts


def width(op, operands):
    if op in MOVES16:
        return 16
    if op == "mov":
        reg = [x.strip() for x in operands.split(",") if "(" not in x][0]
        return 8 if reg.startswith("%r") and not reg.endswith("d") else 4
    return WIDTH.get(op)


def main():
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    counts, per = executed(sys.argv[1]), float(sys.argv[3])
    function = source = None
    accesses = collections.defaultdict(list)
    for line in open(sys.argv[2]):
        m = re.match(r"^[0-9a-f]+ <(.*)>:$", line)
        if m:
            function = m.group(1)
            continue
        m = re.match(r"^(/\S+):(\d+)", line)
        if m:
            source = m.group(1).split("/")[-1] + ":" + m.group(2)
            continue
        m = re.match(r"^\s*([0-9a-f]+):\s+(\S+)\s*(.*)$", line)
        if not m or int(m.group(1), 16) not in counts or "(%rsp)" not in m.group(3):
            continue
        op, operands = m.group(2), m.group(3)
        size = width(op, operands)
        if size is None:
            continue
        off = re.search(r"(-?0x[0-9a-f]+|)\(%rsp\)", operands).group(1)
        store = op.startswith("mov") and "(" in operands.split(",")[-1]
        n = counts[int(m.group(1), 16)] / per
        accesses[function].append((int(off, 16) if off else 0, size, store, n, op, source))
    rows = []
    for function, acc in accesses.items():
        stores = [a for a in acc if a[2]]
        for off, size, store, n, op, source in acc:
            if size == 16:
                rows.append((n, "16-byte " + ("store" if store else "load"), op, off, source, function))
            if store:
                continue
            hit = [s for s in stores if s[0] < off + size and off < s[0] + s[1]]
            if hit and not any(s[0] <= off and off + size <= s[0] + s[1] for s in hit):
                rows.append((n, "straddles stores", op, off, source, function))
    for n, what, op, off, source, function in sorted(rows, key=lambda r: -r[0]):
        print(f"{n:7.2f}  {what:16s}  {op:8s} {off:#6x}(%rsp)  {source}  {function[:80]}")
    if not rows:
        print("no executed 16-byte stack moves or straddling stack loads")


if __name__ == "__main__":
    main()
