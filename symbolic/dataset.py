"""The symbolic dataset: per transition, the binarised symbols before and after the action.

Arrays (S samples, N objects padded to the largest count, B bits, H relation heads)::

    pre_bits  (S, N, B)    bool  object-symbol bits before the action
    pre_rel   (S, H, N, N) bool  rel[s, h, i, j]: relation head h holds from object i to j
    action    (S, 4)       int   [x index (grasped), g (grasp offset), y index (released on), r (release offset)]
    post_bits (S, N, B)    bool
    post_rel  (S, H, N, N) bool
    mask      (S, N)       bool  real objects; padded objects are False and carry no bits/relations

Stored as ``symbols.npz`` with exactly these keys.
"""
from __future__ import annotations

import os
from collections import Counter
from dataclasses import dataclass
from pathlib import Path
from typing import Sequence

import numpy as np

from common.cli import atomic_file

OFFSETS = (-1, 0, 1)
KEYS = ("pre_bits", "pre_rel", "action", "post_bits", "post_rel", "mask")


def _as_bool(name: str, a, where: str) -> np.ndarray:
    a = np.asarray(a)
    if a.dtype == bool:
        return a
    if a.dtype.kind in "iuf" and a.size and not np.isin(a, (0, 1)).all():
        raise ValueError(f"{where}: {name} must be binary (bool or 0/1), found other values")
    if a.dtype.kind not in "iufb":
        raise ValueError(f"{where}: {name} must be a bool array, got dtype {a.dtype}")
    return a.astype(bool)


@dataclass(frozen=True, eq=False)
class SymbolicDataset:
    pre_bits: np.ndarray
    pre_rel: np.ndarray
    action: np.ndarray
    post_bits: np.ndarray
    post_rel: np.ndarray
    mask: np.ndarray
    source: str = "SymbolicDataset"  # where it came from, for error messages

    def __post_init__(self):
        where = self.source
        for k in ("pre_bits", "pre_rel", "post_bits", "post_rel", "mask"):
            object.__setattr__(self, k, _as_bool(k, getattr(self, k), where))
        act = np.asarray(self.action)
        if act.dtype.kind not in "iu" and not (act.dtype.kind == "f" and np.all(act == np.round(act))):
            raise ValueError(f"{where}: action must be integer, got dtype {act.dtype}")
        object.__setattr__(self, "action", act.astype(np.int64))
        self.validate()

    # -- shape --------------------------------------------------------------------------------
    @property
    def n_samples(self) -> int:
        return self.pre_bits.shape[0]

    @property
    def n_objects(self) -> int:
        return self.pre_bits.shape[1]

    @property
    def n_bits(self) -> int:
        return self.pre_bits.shape[2]

    @property
    def n_heads(self) -> int:
        return self.pre_rel.shape[1]

    def __len__(self) -> int:
        return self.n_samples

    def validate(self) -> None:
        """Raise ValueError with a one-line message naming the problem."""
        w = self.source
        pb, pr, a, qb, qr, m = (self.pre_bits, self.pre_rel, self.action, self.post_bits,
                                self.post_rel, self.mask)
        if pb.ndim != 3:
            raise ValueError(f"{w}: pre_bits must be (S, N, B), got shape {pb.shape}")
        S, N, B = pb.shape
        if pr.ndim != 4 or pr.shape[0] != S or pr.shape[2:] != (N, N):
            raise ValueError(f"{w}: pre_rel must be (S, H, N, N) = ({S}, H, {N}, {N}), got {pr.shape}")
        if qb.shape != pb.shape:
            raise ValueError(f"{w}: post_bits shape {qb.shape} differs from pre_bits {pb.shape}")
        if qr.shape != pr.shape:
            raise ValueError(f"{w}: post_rel shape {qr.shape} differs from pre_rel {pr.shape}")
        if a.shape != (S, 4):
            raise ValueError(f"{w}: action must be (S, 4) = ({S}, 4) [x, g, y, r], got {a.shape}")
        if m.shape != (S, N):
            raise ValueError(f"{w}: mask must be (S, N) = ({S}, {N}), got {m.shape}")
        if S == 0:
            return
        x, g, y, r = a.T
        for name, idx in (("x", x), ("y", y)):
            bad = np.flatnonzero((idx < 0) | (idx >= N))
            if bad.size:
                raise ValueError(f"{w}: action {name} index out of range [0, {N}) in sample {bad[0]}: {idx[bad[0]]}")
            bad = np.flatnonzero(~m[np.arange(S), idx])
            if bad.size:
                raise ValueError(f"{w}: action {name} refers to a padded object in sample {bad[0]}")
        for name, off in (("g", g), ("r", r)):
            bad = np.flatnonzero(~np.isin(off, OFFSETS))
            if bad.size:
                raise ValueError(f"{w}: action offset {name} must be in {{-1, 0, 1}}, sample {bad[0]} has {off[bad[0]]}")
        pad = ~m
        for name, bits in (("pre_bits", pb), ("post_bits", qb)):
            bad = np.flatnonzero((bits & pad[:, :, None]).any(axis=(1, 2)))
            if bad.size:
                raise ValueError(f"{w}: {name} has bits on for a padded object in sample {bad[0]}")
        pair_pad = pad[:, None, :, None] | pad[:, None, None, :]
        for name, rr in (("pre_rel", pr), ("post_rel", qr)):
            bad = np.flatnonzero((rr & pair_pad).any(axis=(1, 2, 3)))
            if bad.size:
                raise ValueError(f"{w}: {name} has a relation involving a padded object in sample {bad[0]}")

    # -- io -----------------------------------------------------------------------------------
    def save(self, path: str | os.PathLike) -> Path:
        """Write ``symbols.npz`` atomically (temporary name, then rename)."""
        path = Path(path)
        with atomic_file(path, "wb") as f:
            np.savez_compressed(f, **{k: getattr(self, k) for k in KEYS})
        return path

    @staticmethod
    def load(path: str | os.PathLike) -> "SymbolicDataset":
        path = Path(path)
        if path.is_dir():
            path = path / "symbols.npz"
        if not path.exists():
            raise ValueError(f"{path}: no such file")
        try:
            with np.load(path, allow_pickle=False) as f:
                files = list(f.files)
                arrays = {k: f[k] for k in KEYS if k in files}
        except Exception as e:  # not a zip, corrupt, pickled objects, ...
            msg = str(e).splitlines()[0] if str(e) else ""
            raise ValueError(f"{path}: cannot read as .npz ({type(e).__name__}: {msg})") from None
        missing = [k for k in KEYS if k not in arrays]
        if missing:
            raise ValueError(f"{path}: missing arrays {missing} (has {sorted(files)})")
        return SymbolicDataset(**arrays, source=str(path))

    # -- composition ----------------------------------------------------------------------------
    def subset(self, index) -> "SymbolicDataset":
        index = np.asarray(index)
        return SymbolicDataset(*(getattr(self, k)[index] for k in KEYS), source=self.source)

    def pad_to(self, n_objects: int) -> "SymbolicDataset":
        """Pad the object axis with masked-out objects up to ``n_objects``."""
        N = self.n_objects
        if n_objects < N:
            raise ValueError(f"{self.source}: cannot pad {N} objects down to {n_objects}")
        if n_objects == N:
            return self
        p = n_objects - N
        bits = lambda b: np.pad(b, ((0, 0), (0, p), (0, 0)))
        rels = lambda r: np.pad(r, ((0, 0), (0, 0), (0, p), (0, p)))
        return SymbolicDataset(bits(self.pre_bits), rels(self.pre_rel), self.action,
                               bits(self.post_bits), rels(self.post_rel),
                               np.pad(self.mask, ((0, 0), (0, p))), source=self.source)

    @staticmethod
    def concatenate(datasets: Sequence["SymbolicDataset"]) -> "SymbolicDataset":
        """Join datasets with possibly different object counts (padded to the largest)."""
        if not datasets:
            raise ValueError("concatenate: no datasets")
        B, H = datasets[0].n_bits, datasets[0].n_heads
        for d in datasets:
            if (d.n_bits, d.n_heads) != (B, H):
                raise ValueError(f"{d.source}: has {d.n_bits} bits / {d.n_heads} heads, expected {B} / {H}")
        N = max(d.n_objects for d in datasets)
        ds = [d.pad_to(N) for d in datasets]
        return SymbolicDataset(*(np.concatenate([getattr(d, k) for d in ds]) for k in KEYS),
                               source="+".join(d.source for d in datasets))

    def split(self, fractions: Sequence[float], rng: np.random.Generator) -> list["SymbolicDataset"]:
        """Random split by fractions (the last part takes the remainder)."""
        perm = rng.permutation(self.n_samples)
        cuts = np.cumsum([int(round(f * self.n_samples)) for f in fractions[:-1]])
        return [self.subset(np.sort(p)) for p in np.split(perm, cuts)]

    # -- statistics -----------------------------------------------------------------------------
    def untouched_mask(self) -> np.ndarray:
        """(S, N) bool: real objects that are neither the grasped ?x nor the released-on ?y."""
        m = self.mask.copy()
        s = np.arange(self.n_samples)
        m[s, self.action[:, 0]] = False
        m[s, self.action[:, 2]] = False
        return m

    def summary(self) -> dict:
        """Statistics of the symbols. Definitions (objects = real, unmasked objects; an
        *untouched* object is one that is neither ?x nor ?y of the transition):

        - ``object_symbols``: distinct pre-state bit vectors (as strings, bit 0 first) with counts.
        - ``bit_on_rate[b]``: share of objects whose bit b is on (pre-states).
        - ``rel_on_rate[h]``: share of ordered pairs of distinct objects (i, j) with rel h on;
          ``self_rel_on_rate[h]``: share of objects with rel h (i, i) on.
        - ``stability.untouched_bits``: share of untouched objects whose bits are identical pre/post.
        - ``stability.untouched_pairs``: share of ordered pairs (i, j), both untouched (i == j
          included), whose relation vector over all heads is identical pre/post.
        - ``stability.untouched_with_bound``: share of (untouched z, o in {?x, ?y}, direction)
          whose relation vector over all heads is identical pre/post.
        - ``stability.untouched_all``: share of untouched objects whose bits and every relation
          to or from any object are identical pre/post.
        - ``change_rate``: share of samples where anything changed; ``bound_bits_change_rate``
          for ?x's and ?y's bits.
        """
        S, N, B, H = self.n_samples, self.n_objects, self.n_bits, self.n_heads
        m = self.mask
        out: dict = {"samples": S, "max_objects": N, "bits": B, "heads": H,
                     "objects_per_sample": {str(k): int(v) for k, v in
                                            sorted(Counter(m.sum(1).tolist()).items())}}
        # a table placement (x == y) is its own kind, r = "table" (symbolic.operators.TABLE_R)
        table = self.action[:, 0] == self.action[:, 2]
        kinds = Counter(f"g={g},r={'table' if t else r}"
                        for g, r, t in zip(self.action[:, 1].tolist(), self.action[:, 3].tolist(), table.tolist()))
        out["action_kinds"] = dict(sorted(kinds.items()))
        out["table_placements"] = int((self.action[:, 0] == self.action[:, 2]).sum())
        vecs = self.pre_bits[m]
        strings = Counter("".join("1" if v else "0" for v in row) for row in vecs)
        out["object_symbols"] = dict(strings.most_common())
        n_obj = max(int(m.sum()), 1)
        out["bit_on_rate"] = [float(vecs[:, b].sum() / n_obj) for b in range(B)]
        eye = np.eye(N, dtype=bool)[None]
        pairs = (m[:, :, None] & m[:, None, :]) & ~eye
        n_pairs = max(int(pairs.sum()), 1)
        out["rel_on_rate"] = [float((self.pre_rel[:, h] & pairs).sum() / n_pairs) for h in range(H)]
        selfm = m[:, :, None] & eye
        out["self_rel_on_rate"] = [float((self.pre_rel[:, h] & selfm).sum() / n_obj) for h in range(H)]

        u = self.untouched_mask()
        bits_same = (self.pre_bits == self.post_bits).all(axis=2)  # (S, N)
        rel_same = (self.pre_rel == self.post_rel).all(axis=1)  # (S, N, N)
        stab: dict = {"untouched_objects": int(u.sum())}

        def rate(ok, where):
            n = int(where.sum())
            return float((ok & where).sum() / n) if n else None

        stab["untouched_bits"] = rate(bits_same, u)
        stab["untouched_pairs"] = rate(rel_same, u[:, :, None] & u[:, None, :])
        s = np.arange(S)
        with_bound = []
        for col in (0, 2):
            o = self.action[:, col]
            with_bound.append(rel_same[s, :, o] & u)   # z -> o
            with_bound.append(rel_same[s, o, :] & u)   # o -> z
        wb = np.stack(with_bound)
        stab["untouched_with_bound"] = rate(wb, np.broadcast_to(u, wb.shape))
        pair_ok = rel_same | ~(m[:, :, None] & m[:, None, :])
        all_ok = bits_same & pair_ok.all(axis=2) & pair_ok.all(axis=1)
        stab["untouched_all"] = rate(all_ok, u)
        out["stability"] = stab
        changed = ~(bits_same.all(1) & rel_same.all(axis=(1, 2)))
        out["change_rate"] = float(changed.mean()) if S else 0.0
        xb = bits_same[s, self.action[:, 0]]
        yb = bits_same[s, self.action[:, 2]]
        out["bound_bits_change_rate"] = {"x": float((~xb).mean()) if S else 0.0,
                                         "y": float((~yb).mean()) if S else 0.0}
        return out

    def summary_markdown(self) -> str:
        s = self.summary()
        st = s["stability"]
        fmt = lambda v: "n/a" if v is None else f"{v:.4f}"
        lines = [
            f"- samples: {s['samples']}, objects per sample: {s['objects_per_sample']}, "
            f"bits: {s['bits']}, relation heads: {s['heads']}",
            f"- action kinds (g, r): {s['action_kinds']}",
            f"- distinct object symbols: {len(s['object_symbols'])} "
            f"(top: {dict(list(s['object_symbols'].items())[:8])})",
            "- bit on-rate: " + ", ".join(f"b{i}={v:.3f}" for i, v in enumerate(s["bit_on_rate"])),
            "- relation on-rate (i != j): " + ", ".join(f"r{h}={v:.3f}" for h, v in enumerate(s["rel_on_rate"])),
            "- self-relation on-rate: " + ", ".join(f"r{h}={v:.3f}" for h, v in enumerate(s["self_rel_on_rate"])),
            f"- samples with any change: {s['change_rate']:.4f}; ?x bits changed: "
            f"{s['bound_bits_change_rate']['x']:.4f}, ?y bits changed: {s['bound_bits_change_rate']['y']:.4f}",
            f"- stability of untouched objects ({st['untouched_objects']}): bits {fmt(st['untouched_bits'])}, "
            f"relations among untouched {fmt(st['untouched_pairs'])}, relations with ?x/?y "
            f"{fmt(st['untouched_with_bound'])}, everything {fmt(st['untouched_all'])}",
        ]
        return "\n".join(lines)


def load(path: str | os.PathLike) -> SymbolicDataset:
    return SymbolicDataset.load(path)
