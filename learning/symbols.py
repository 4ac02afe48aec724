"""The one deterministic symbol function that symbolic/ calls.

    bits, relations = encode(model, obj, mask, action=None)

- `obj` (B, N, 9) raw world-frame object features (perception's FEATURES), `mask` (B, N)
  bool; numpy arrays or tensors. `action` (B, 4) is needed only by "paper"-frame models
  (their inputs are relative to the grasped object); "state"-frame models ignore it.
- No Gumbel noise: a bit (or relation) is on when its logit is positive.
- `bits` (B, N, n_bits) bool; `relations` (B, H, N, N) bool, relations[b, h, i, j] is
  head h's relation from object i to object j (row i aggregates column j's message).
- Padded objects are False everywhere: their bits, and their relation rows and columns.
- Models without relation heads (Attentive DeepSym) give relations of shape (B, 0, N, N).
  DeepSym has a per-scene code, not object symbols, and is refused.
"""
from __future__ import annotations

import numpy as np
import torch

from .models import EffectModel


def _tensor(a, dtype):
    return a.to(dtype) if isinstance(a, torch.Tensor) else torch.as_tensor(np.asarray(a), dtype=dtype)


@torch.no_grad()
def encode(model: EffectModel, obj, mask, action=None, batch_size: int = 8192):
    """-> (bits (B, N, n_bits) bool, relations (B, H, N, N) bool), numpy arrays."""
    if model.config.kind == "deepsym":
        raise ValueError("DeepSym has no per-object symbols; use a relational or attentive model")
    obj = _tensor(obj, torch.float32)  # (B, N, 9)
    mask = _tensor(mask, torch.bool)  # (B, N)
    B, N = mask.shape
    if obj.ndim != 3 or obj.shape[:2] != (B, N) or obj.shape[2] != 9:
        raise ValueError(f"obj must be (B, N, 9) matching mask {tuple(mask.shape)}, got {tuple(obj.shape)}")
    if action is None:
        if model.config.frame == "paper":
            raise ValueError("a 'paper'-frame model needs the action to compute symbols")
        action = torch.zeros(B, 4, dtype=torch.long)  # unused by the state frame
    action = _tensor(action, torch.long)  # (B, 4)
    was = model.training
    model.eval()
    bits, rels = [], []
    for s in range(0, B, batch_size):  # chunks of samples, not objects
        sl = slice(s, s + batch_size)
        m = mask[sl]  # (b, N)
        bit_logits, rel_logits = model.symbol_logits(obj[sl], m, action[sl])
        bits.append((bit_logits > 0) & m[..., None])  # (b, N, n_bits)
        if rel_logits is None:
            rels.append(torch.zeros(m.shape[0], 0, N, N, dtype=torch.bool))
        else:
            pair = m[:, None, :, None] & m[:, None, None, :]  # (b, 1, N, N)
            rels.append((rel_logits > 0) & pair)  # (b, H, N, N)
    model.train(was)
    if B == 0:
        H = getattr(model.config, "n_heads", 0) if model.config.kind == "relational" else 0
        return np.zeros((0, N, model.config.n_bits), bool), np.zeros((0, H, N, N), bool)
    return torch.cat(bits).numpy(), torch.cat(rels).numpy()


def bits_to_codes(bits: np.ndarray) -> np.ndarray:
    """(..., n_bits) bool -> (...,) strings like '0101' (bit 0 first), as in the paper's figures."""
    chars = np.where(bits, "1", "0")
    return np.array(["".join(r) for r in chars.reshape(-1, bits.shape[-1])]).reshape(bits.shape[:-1])
