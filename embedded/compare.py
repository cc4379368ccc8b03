#!/usr/bin/env python3
"""Compares the vector set printed on the Cortex-M4F (QEMU) with the host's (libm feature).

Usage: compare.py TARGET_OUTPUT HOST_OUTPUT

Both are lines `name: bits bits ...` (f32 bit patterns in hex); lines starting with `#` are
comments (calibration, instruction counts) and are ignored. The target is bit-identical
results: the two runs execute the same IEEE 754 single-precision operations (Rust does not
fuse multiply-adds on its own, libm is the same Rust code on both, and the M4F's FPU is used
with default-NaN off and flush-to-zero off, i.e. IEEE semantics). The one allowed
difference is the payload or sign of a NaN (x86 and ARM create different default NaNs);
any other difference is printed with its distance in ulps and fails the comparison.
"""
import struct
import sys


def parse(path):
    rows = []
    with open(path) as f:
        for line in f:
            line = line.rstrip("\n")
            if not line or line.startswith("#"):
                continue
            name, _, values = line.rpartition(":")
            rows.append((name, [int(v, 16) for v in values.split()]))
    return rows


def is_nan(bits):
    return (bits & 0x7F800000) == 0x7F800000 and (bits & 0x007FFFFF) != 0


def ordered(bits):
    """Bits to an integer that orders like the float (for ulp distances)."""
    return bits if bits < 0x80000000 else 0x80000000 - bits


def main():
    target, host = parse(sys.argv[1]), parse(sys.argv[2])
    if [n for n, _ in target] != [n for n, _ in host]:
        print("the two runs printed different groups:")
        print("  target:", [n for n, _ in target])
        print("  host:  ", [n for n, _ in host])
        return 1
    values = nans = 0
    bad = []
    for (name, t), (_, h) in zip(target, host):
        if len(t) != len(h):
            bad.append(f"{name}: {len(t)} values on the target, {len(h)} on the host")
            continue
        for i, (a, b) in enumerate(zip(t, h)):
            values += 1
            if a == b:
                continue
            if is_nan(a) and is_nan(b):
                nans += 1
                continue
            fa, fb = (struct.unpack("<f", struct.pack("<I", x))[0] for x in (a, b))
            bad.append(f"{name}[{i}]: target {a:08x} ({fa!r}), host {b:08x} ({fb!r}), {abs(ordered(a) - ordered(b))} ulps")
    print(f"{len(target)} groups, {values} values: {values - nans - len(bad)} bit-identical, {nans} NaN on both (payload may differ), {len(bad)} different")
    for b in bad:
        print("  " + b)
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
