#!/usr/bin/python3
"""Independent check of ttlsim's HDF5 io with h5py (tests/io/test_hdf5_file.cpp runs it).

  h5py_check.py verify FILE   asserts the content test_hdf5_file.cpp wrote (exit 0 if all match)
  h5py_check.py write FILE    writes a file in h5py's own conventions for the C++ reader to check
"""
import sys

import h5py
import numpy as np


def verify(path):
    with h5py.File(path, "r") as f:
        x = f["timeseries/isi/12"]
        assert x.dtype == np.float64, x.dtype
        assert x.shape == (5,), x.shape
        assert np.array_equal(x[()], np.arange(5) * 0.5 - 1.0), x[()]
        assert x.attrs["units"] == "Hz", x.attrs["units"]
        cube = f["cube"][()]
        assert cube.shape == (2, 3, 4), cube.shape
        # Row-major: element [i, j, k] holds 100 i + 10 j + k.
        i, j, k = np.meshgrid(range(2), range(3), range(4), indexing="ij")
        assert np.array_equal(cube, 100.0 * i + 10.0 * j + k)
        m = f["matrix"][()]
        assert m.shape == (2, 3) and m[0, 2] == 3.0 and m[1, 0] == 4.0, m
        n = f["counts"]
        assert n.dtype == np.int64 and list(n[()]) == [1, -2, 3 << 40], n[()]
        s = f["note"][()]
        assert (s.decode() if isinstance(s, bytes) else s) == "hello, wörld", s
        r = f["/"].attrs
        assert r["fs"] == 16.0 and r["n"] == 7 and r["name"] == "ttlsim", dict(r)
        assert np.array_equal(r["coeffs"], [1.5, -2.5, 3.5])
    return 0


def write(path):
    with h5py.File(path, "w") as f:
        d = f.create_dataset("tcb/x", data=np.arange(12, dtype=np.float32).reshape(4, 3))
        d.attrs["units"] = "m"
        f.create_dataset("ints", data=np.array([3, 4, 5], dtype=np.int32))
        f.create_dataset("fixed", data=np.bytes_("fixed-len"))
        f.create_dataset("labels", data=np.array([b"a", b"b"]))
        f.attrs["t0"] = np.float64(2.5)
        f.attrs["size"] = np.int32(4)
        f.attrs["dt"] = np.float32(0.25)
        f.attrs["version"] = "2.0.1"
        f.attrs["fixed_attr"] = np.bytes_("abc")
    return 0


if __name__ == "__main__":
    sys.exit({"verify": verify, "write": write}[sys.argv[1]](sys.argv[2]))
