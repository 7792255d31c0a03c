"""Recompute the integrity seal of a results file (results-schema/README.md, "Integrity") with
h5py, independently of ttlsim: `reseal.py FILE` rewrites it after a test edited the file on
purpose, `reseal.py --check FILE` exits 1 unless the stored seal equals the recomputed one."""
import hashlib
import sys

import h5py

MAGIC = b"ttlsim-results-seal 1"


def seal_text(path):
    entries = []
    with h5py.File(path, "r") as f:
        ub = f.userblock_size

        def hard(name):  # reached through hard links only (not into the bulk files)
            parts = name.split("/")
            return all(isinstance(f.get("/".join(parts[: k + 1]), getlink=True), h5py.HardLink)
                       for k in range(len(parts)))

        def visit(name):
            if hard(name) and isinstance(f[name], h5py.Dataset):
                ds = f[name]
                offset, size = ds.id.get_offset(), ds.id.get_storage_size()
                if offset is not None and size > 0:
                    entries.append((name, offset, size))

        f.visit(visit)
    data = open(path, "rb").read()
    lines = [MAGIC, b"file " + hashlib.sha256(data[ub:]).hexdigest().encode()]
    for name, offset, size in sorted(entries):
        digest = hashlib.sha256(data[offset : offset + size]).hexdigest()
        lines.append(f"{offset} {size} {digest} {name}".encode())
    text = b"\n".join(lines) + b"\n"
    return ub, text + b"end " + hashlib.sha256(text).hexdigest().encode() + b"\n"


def stored(path, ub):
    head = open(path, "rb").read(ub)
    return head[: head.index(b"\0")] if b"\0" in head else head


if __name__ == "__main__":
    check = sys.argv[1] == "--check"
    path = sys.argv[-1]
    ub, text = seal_text(path)
    if check:
        # Line order may differ (ttlsim lists datasets in HDF5's visiting order): compare the
        # sorted lines, and the stored end line against the stored text.
        have = stored(path, ub)
        body, end = have[: have.rindex(b"end ")], have[have.rindex(b"end ") :]
        if end != b"end " + hashlib.sha256(body).hexdigest().encode() + b"\n":
            sys.exit(f"{path}: the stored seal's end line does not match its text")
        mine, theirs = sorted(text.split(b"\n")[:-2]), sorted(body.split(b"\n")[:-1])
        if mine != theirs:
            sys.exit(f"{path}: stored seal differs from the recomputed one: {set(theirs) ^ set(mine)}")
        print(f"{path}: seal matches ({len(mine) - 2} datasets)")
    else:
        assert len(text) <= ub, "seal does not fit the user block"
        with open(path, "r+b") as out:
            out.write(text.ljust(ub, b"\0"))
