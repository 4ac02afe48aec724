"""Small shared pieces of the learning tests: fast training flags, checkpoint weights, a random batch."""
from __future__ import annotations

import torch

# the small, single-threaded training the learning CLI tests run
FAST = ["--batch-size", "64", "--hidden", "32", "--no-progress", "--threads", "1"]


def load_state(path):
    """The model weights of a checkpoint file."""
    return torch.load(path, weights_only=True)["model"]


def same_weights(a, b) -> bool:
    return a.keys() == b.keys() and all(torch.equal(a[k], b[k]) for k in a)


def random_batch(B=6, N=4, seed=0):
    """Random raw features, some samples with padded slots; action on real objects."""
    g = torch.Generator().manual_seed(seed)
    obj = torch.rand(B, N, 9, generator=g)
    obj[..., 0] = (obj[..., 0] > 0.5).float()
    obj[..., 1] = 1 - obj[..., 0]
    counts = torch.randint(2, N + 1, (B,), generator=g)
    mask = torch.arange(N)[None] < counts[:, None]  # (B, N)
    obj = obj * mask[..., None]
    grasp = (torch.rand(B, generator=g) * counts).long()
    target = (grasp + 1 + (torch.rand(B, generator=g) * (counts - 1)).long()) % counts
    offs = torch.randint(-1, 2, (B, 2), generator=g)
    action = torch.stack([grasp, offs[:, 0], target, offs[:, 1]], dim=1)
    return obj, mask, action
