#!/usr/bin/env python3
"""No f64 soft-float in the f32-only probes, read from one linked program (`probes.rs`).

    python3 embedded/no_f64.py OBJDUMP ELF

Disassembles the ELF (llvm-objdump, demangled), builds the direct call graph (`bl`, `b`,
`b.w` and conditional branches to another symbol: calls and tail calls) and follows it from
each `probe_*` function. A probe that reaches an f64 soft-float routine (`__adddf3`,
`__subdf3`, `__muldf3`, `__divdf3` and their `__aeabi_d*` names) fails, naming the path from
the probe to the routine, so the first function on it that is not the probe's own code is
the one that computes in f64. The control (`probe_control_*`) must reach them, or the check
proves nothing. And every function that calls a soft-float routine must be reached from the
control, so a call the graph misses (through a function pointer) cannot hide one: the check
fails if any caller of f64 arithmetic is reachable from no probe's graph.
"""
import collections
import re
import subprocess
import sys

objdump, elf = sys.argv[1], sys.argv[2]
F64 = re.compile(r"^(__(add|sub|mul|div)df3|__aeabi_d(add|sub|mul|div|rsub))$")
dis = subprocess.run([objdump, "-d", "-C", "--no-show-raw-insn", elf], capture_output=True, text=True, check=True).stdout
head = re.compile(r"^[0-9a-f]+ <(.*)>:$")
branch = re.compile(r"\s(?:bl|blx|b|b\.w|b[a-z]{2}|b[a-z]{2}\.w|cbn?z)\s+(?:r\d+,\s*)?(?:#-?\d+\s+)?(?:0x)?[0-9a-f]+\s+<([^>+]*)(?:\+0x[0-9a-f]+)?>")
indirect = re.compile(r"\s(?:blx|bx)\s+r\d+")
calls = collections.defaultdict(set)
indirect_in = set()
fn = None
for line in dis.splitlines():
    m = head.match(line)
    if m:
        fn = m.group(1)
        calls.setdefault(fn, set())
        continue
    if fn is None:
        continue
    b = branch.search(line)
    # `_start` is the root, never a callee: a branch into it from the panic path is the
    # shared `loop {}` at its end (the panic handler's body), not a call of the probes.
    if b and b.group(1) not in (fn, "_start"):
        calls[fn].add(b.group(1))
    elif indirect.search(line) and "bx\tlr" not in line and "bx lr" not in line:
        indirect_in.add(fn)


def short(name):
    return re.sub(r"::h[0-9a-f]{16}$", "", name).replace("probes::bare::", "")


def reach(root):
    prev = {root: None}
    queue = collections.deque([root])
    while queue:
        f = queue.popleft()
        for g in sorted(calls.get(f, ())):
            if g not in prev:
                prev[g] = f
                queue.append(g)
    return prev


def path(prev, to):
    p = [to]
    while prev[p[-1]] is not None:
        p.append(prev[p[-1]])
    return " -> ".join(short(x) for x in reversed(p))


probes = sorted(f for f in calls if re.search(r"(^|::)probe_[a-z0-9_]+$", short(f)))
if len(probes) < 9:
    sys.exit(f"expected 9 probe functions in {elf}, found {len(probes)}: {[short(p) for p in probes]}")
f64_callers = {f for f, cs in calls.items() if any(F64.match(c) for c in cs)}
failed = False
control_reach = set()
for p in probes:
    prev = reach(p)
    hits = sorted(g for g in prev if F64.match(g))
    name = short(p).split("::")[-1]
    gaps = sorted(short(f) for f in prev if f in indirect_in)
    note = f" (indirect calls in: {', '.join(gaps)})" if gaps else ""
    if "probe_control_" in p:
        control_reach = set(prev)
        if not hits:
            print(f"control {name}: no f64 soft-float reached: the check proves nothing", file=sys.stderr)
            failed = True
        else:
            print(f"control {name}: f64 soft-float reached, as it must be: {path(prev, hits[0])}")
    elif hits:
        failed = True
        print(f"{name}: f64 soft-float linked into an f32-only program:", file=sys.stderr)
        for h in hits:
            print(f"    {path(prev, h)}", file=sys.stderr)
    else:
        print(f"{name}: no f64 soft-float{note}")
unreached = sorted(short(f) for f in f64_callers if f not in control_reach)
if unreached:
    failed = True
    print(f"f64 soft-float called from functions the control does not reach: {unreached}", file=sys.stderr)
sys.exit(1 if failed else 0)
