#!/usr/bin/env python3
"""Where the no-panic proof fails: the call paths from each wrapper into a panic.

Build the wrappers without their guards first (`cargo build --release --features
find-panics`, which also keeps each wrapper out of line), then run this script. It reads the
disassembly (`objdump -d -C`), builds the direct call graph (call and jmp to a symbol) and
prints, for each wrapper that can reach `core::panicking::*`, `core::slice::index::*_fail`,
`core::option::expect_failed`, `core::result::unwrap_failed` or `rust_panic`, the shortest
call path to it: the last phong function on that path is the panic site to look at.

    python3 find-panics.py [binary] [wrapper ...]
"""
import collections
import re
import subprocess
import sys

binary = sys.argv[1] if len(sys.argv) > 1 else "target/release/phong-no-panic"
only = set(sys.argv[2:])
PANIC = re.compile(r"core::panicking::|core::slice::index::.*fail|expect_failed|unwrap_failed|rust_panic|panic_bounds_check|core::panic::")
dis = subprocess.run(["objdump", "-d", "-C", "--no-show-raw-insn", binary], capture_output=True, text=True, check=True).stdout
head = re.compile(r"^[0-9a-f]+ <(.*)>:$")
call = re.compile(r"\s(?:call|jmp|j[a-z]+)\s+[0-9a-f]+ <([^>+]*)(?:\+0x[0-9a-f]+)?>")
calls = collections.defaultdict(set)
sites = collections.defaultdict(list)  # (caller, callee) -> call addresses
addr = re.compile(r"^\s*([0-9a-f]+):")
fn = None
for line in dis.splitlines():
    m = head.match(line)
    if m:
        fn = m.group(1)
        continue
    if fn:
        c = call.search(line)
        if c and c.group(1) != fn:
            calls[fn].add(c.group(1))
            if PANIC.search(c.group(1)):
                sites[(fn, c.group(1))].append(addr.match(line).group(1))


def short(name):
    return re.sub(r"::h[0-9a-f]{16}$", "", name)


roots = [f for f in calls if re.fullmatch(r"phong_no_panic::[a-z0-9_]+", f) and not f.endswith("::main")]
bad = 0
for root in sorted(roots, key=short):
    name = short(root).split("::")[-1]
    if only and name not in only:
        continue
    prev = {root: None}
    queue = collections.deque([root])
    hits = []
    while queue:
        f = queue.popleft()
        for g in sorted(calls.get(f, ())):
            if g in prev:
                continue
            prev[g] = f
            if PANIC.search(g):
                hits.append(g)
            else:
                queue.append(g)
    if not hits:
        print(f"{name}: no path to a panic")
        continue
    bad += 1
    print(f"{name}: {len(hits)} panic function(s) reachable")
    for h in hits:
        path = [h]
        while prev[path[-1]] is not None:
            path.append(prev[path[-1]])
        print("    " + "  <-  ".join(short(p) for p in path))
        # With line tables (CARGO_PROFILE_RELEASE_DEBUG=line-tables-only), the innermost
        # line of the project's own code (not core's) at each call into the panic.
        lines = collections.Counter()
        for a in sites[(path[1], h)]:
            out = subprocess.run(["addr2line", "-i", "-e", binary, a], capture_output=True, text=True).stdout.split()
            ours = [o.split("/proof/")[-1] for o in out if "/rustc/" not in o and "?" not in o and "/.cargo/" not in o]
            if ours:
                lines[ours[0]] += 1
        for line, n in sorted(lines.items()):
            print(f"        at {line} ({n} call{'s' if n > 1 else ''})")
sys.exit(1 if bad else 0)
