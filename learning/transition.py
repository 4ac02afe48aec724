"""A symbolic transition head: predict the post-state symbols from the pre-state ones (ours).

The paper trains the symbols for effect prediction only; nothing asks that the symbols of
the state after an action follow from the symbols before it, which is what a PDDL domain
built from them has to assume (symbolic/). With `--symbolic-weight W > 0` learning.train
adds W x this head's loss to the effect loss:

    z, A   = symbols of the pre-state (Gumbel samples, as the effect decoder sees them)
    z', A' = the post-state's deterministic symbols (logit > 0) from the same encoder and
             relation heads, as constants (stop-gradient)
    loss   = BCE(transition(z, A, action) -> logits of (z', A'), targets z', A')

With frozen targets (the default) the gradient reaches the encoder through the pre-state
side only: the pre-state symbols learn to carry what the next symbols depend on, and the
targets are constants, as in self-predictive representation learning (BYOL, SPR). With
`--symbolic-targets trained` the post-state symbols are Gumbel samples with
straight-through gradients, so they also learn to be what the pre-state can tell. That
rewards symbols that never change, and some do collapse. Measured (benchmarks.symbol_training,
README): on data/main (65 epochs) frozen targets at weight 1 raise the operators' exact
match by 3-4 points, trained targets at weight 0.3 by 4-8 points (few constant symbols),
and at weights 0.5 and 1 by up to 13, with most object bits constant and a higher effect
error. On the smaller data/dev, trained targets at weight 0.3 and 1 made all four object
bits constant, and frozen targets lowered the exact match.

The head is one round of relational message passing over the learned relations, so a
third object's symbols (a block riding on the lifted one) can inform the prediction:
    e_i   = concat(z_i, a_i)
    m_i   = concat_h(sum_j A_h[i, j] e_j, sum_j A_h[j, i] e_j)       out- and in-messages
    n_i   = node_mlp(concat(e_i, m_i))
    z'_i  = bit_out(n_i);  A'_{:, i, j} = pair_mlp(concat(n_i, n_j, A_{:, i, j}, A_{:, j, i}))
It is used in training only; symbolic/ extracts its operators from the encoded data as
before.
"""
from __future__ import annotations

import torch
import torch.nn as nn
import torch.nn.functional as F

TARGETS = ("frozen", "trained")  # post-state symbols: constants, or trained through the loss


class SymbolTransition(nn.Module):
    def __init__(self, n_bits: int, n_heads: int, action_features: int, hidden: int, mlp):
        super().__init__()
        e = n_bits + action_features
        self.node = mlp(e + 2 * n_heads * e, hidden, 2, hidden)
        self.bit_out = nn.Linear(hidden, n_bits)
        self.pair = mlp(2 * hidden + 2 * n_heads, hidden, 2, n_heads)

    def forward(self, z, A, action_rows, mask):
        """z (B, N, nb), A (B, H, N, N), action_rows (B, N, af), mask (B, N) ->
        (bit logits (B, N, nb), relation logits (B, H, N, N)) of the post-state."""
        B, H, N, _ = A.shape
        e = torch.cat([z, action_rows], dim=-1)  # (B, N, E)
        out_msg = torch.einsum("bhij,bje->bihe", A, e).reshape(B, N, -1)  # (B, N, H*E)
        in_msg = torch.einsum("bhji,bje->bihe", A, e).reshape(B, N, -1)  # (B, N, H*E)
        node = self.node(torch.cat([e, out_msg, in_msg], dim=-1))  # (B, N, hidden)
        node = node * mask.unsqueeze(-1).to(node.dtype)
        ni = node[:, :, None, :].expand(B, N, N, node.shape[-1])  # (B, N, N, hidden) row i
        nj = node[:, None, :, :].expand(B, N, N, node.shape[-1])  # (B, N, N, hidden) column j
        a_ij = A.permute(0, 2, 3, 1)  # (B, N, N, H)
        a_ji = A.permute(0, 3, 2, 1)  # (B, N, N, H)
        rel = self.pair(torch.cat([ni, nj, a_ij, a_ji], dim=-1))  # (B, N, N, H)
        return self.bit_out(node), rel.permute(0, 3, 1, 2)


def transition_loss(pred_bits, pred_rel, post_bits, post_rel, mask) -> torch.Tensor:
    """Mean binary cross-entropy over the real objects' bits and the real pairs' relations.

    The targets are the post-state's symbols as 0/1 constants (see the module docstring)."""
    m = mask.to(pred_bits.dtype)  # (B, N)
    pair = (m[:, None, :, None] * m[:, None, None, :]).expand_as(pred_rel)  # (B, H, N, N)
    bits_m = m.unsqueeze(-1).expand_as(pred_bits)  # (B, N, nb)
    bce_bits = F.binary_cross_entropy_with_logits(pred_bits, post_bits, reduction="none")
    bce_rel = F.binary_cross_entropy_with_logits(pred_rel, post_rel, reduction="none")
    total = (bce_bits * bits_m).sum() + (bce_rel * pair).sum()
    return total / (bits_m.sum() + pair.sum()).clamp_min(1)
