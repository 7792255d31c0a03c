#!/usr/bin/python3
"""Independent reference for NoiseStream (src/core/noise_stream.hpp): a pure-Python Philox4x64-10
(checked against Random123's published known-answer vectors), FNV-1a 64, the uniform map and
Random123's Box-Muller. Prints the C++ arrays pasted into tests/core/test_noise_stream.cpp.
Run: /usr/bin/python3 tests/core/golden_noise_stream.py"""
import math

M64 = (1 << 64) - 1
M0, M1 = 0xD2E7470EE14C6C93, 0xCA5A826395121157  # Philox4x64 multipliers
W0, W1 = 0x9E3779B97F4A7C15, 0xBB67AE8584CAA73B  # Weyl key increments


def philox4x64_10(ctr, key):
    c, k = list(ctr), list(key)
    for r in range(10):
        if r:
            k = [(k[0] + W0) & M64, (k[1] + W1) & M64]
        p0, p1 = M0 * c[0], M1 * c[2]
        c = [(p1 >> 64) ^ c[1] ^ k[0], p1 & M64, (p0 >> 64) ^ c[3] ^ k[1], p0 & M64]
    return c


KAT = [  # Random123 kat_vectors: ctr, key, expected output
    ([0, 0, 0, 0], [0, 0], [0x16554d9eca36314c, 0xdb20fe9d672d0fdc, 0xd7e772cee186176b, 0x7e68b68aec7ba23b]),
    ([M64] * 4, [M64] * 2, [0x87b092c3013fe90b, 0x438c3c67be8d0224, 0x9cc7d7c69cd777b6, 0xa09caebf594f0ba0]),
    ([0x243f6a8885a308d3, 0x13198a2e03707344, 0xa4093822299f31d0, 0x082efa98ec4e6c89],
     [0x452821e638d01377, 0xbe5466cf34e90c6c],
     [0xa528f45403e61d95, 0x38c72dbd566e9788, 0xa5a1610e72fd18b5, 0x57bd43b5e52b7fe6]),
]
for ctr, key, out in KAT:
    assert philox4x64_10(ctr, key) == out, "Philox KAT failed"


def fnv1a64(s, h=0xcbf29ce484222325):
    for b in s.encode():
        h = ((h ^ b) * 0x100000001b3) & M64
    return h


def uniform(w):
    return ((w >> 12) + 0.5) * 2.0**-52


def u01(w):  # Random123 u01<double>(uint64): (0, 1]
    return float(w) * 2.0**-64 + 2.0**-65


def uneg11(w):  # Random123 uneg11<double>(uint64): [-1, 1]
    s = w - (1 << 64) if w >> 63 else w
    return float(s) * 2.0**-63 + 2.0**-64


def boxmuller(w0, w1):
    a = 3.1415926535897932 * uneg11(w0)
    r = math.sqrt(-2.0 * math.log(u01(w1)))
    return math.sin(a) * r, math.cos(a) * r


def draws(seed, task, name_hash, n, domain):
    out = []
    for block in range((n + 3) // 4):
        w = philox4x64_10([block, name_hash, domain, 0], [seed, task])
        if domain == 0:
            out += [uniform(x) for x in w]
        else:
            out += list(boxmuller(w[0], w[1])) + list(boxmuller(w[2], w[3]))
    return out[:n]


def cpp(name, values):
    body = ", ".join(repr(v) for v in values)
    print(f"const double {name}[] = {{{body}}};")


seed, task = 20260101, 7
h = fnv1a64("laser/12")
print(f"// fnv1a64(\"laser/12\") = 0x{h:016x}")
cpp("golden_uniform", draws(seed, task, h, 10, 0))
cpp("golden_gaussian", draws(seed, task, h, 10, 1))
cpp("golden_substream_gaussian", draws(seed, task, fnv1a64("laser/12/f-4"), 6, 1))
