"""Relational DeepSym and its two baselines, DeepSym and Attentive DeepSym.

Every model maps raw object features (B, N, 9) + mask (B, N) + action (B, 4) to a predicted
effect per object (B, N, 6) in normalised units (`predict` gives metres). Input features
and the per-object action row are built in `learning.features`; the normalisation
statistics are buffers of the model, so `config + state_dict` rebuilds a working model.

Relational DeepSym (the paper, Sec. III-B):
    z_i   = GumbelSigmoid(encoder(o_i))                      object symbol, n_bits
    q, k  = attention(o_i)                                   one MLP, two outputs, per head
    A_j   = GumbelSigmoid(Q_j K_j^T / sqrt(d))               relation matrix of head j
    h_i^j = (A_j @ value(concat(z, a)))_i ;  h_i = concat_j h_i^j
    e_i   = decoder(h_i)
  Padded objects take no part: A is zeroed in their rows and columns.
  relation="pairwise" (our extension, not the paper's): the relation logits of head j are
    pair_mlp(concat(o_i, o_j, o_j - o_i))_j over every ordered pair instead of q_i . k_j.
    A dot product of two per-object codes of absolute positions struggles to express
    "j sits right under i"; the pair MLP sees the displacement directly, and a pair of
    untouched objects keeps exactly its relation when a third one moves.
  relation="pairwise-relative" (ours): the same pair MLP over (type_i, quat_i, type_j,
    quat_j, pos_j - pos_i), without the pair's own position: a relation then reads the same
    wherever, and at whatever height, the pair stands (a two-block stack on a tall tower as
    on the table), which 2-4 object data alone cannot teach an MLP of absolute heights.
DeepSym (baseline): objects reordered [grasped, target, rest...], padded to n_max, flattened;
    one encoder -> Gumbel-sigmoid scene code -> decoder(code, offsets) -> all effects,
    put back in the original object order.
Attentive DeepSym (baseline): per-object encoder -> Gumbel-sigmoid symbols; one layer of
    standard softmax multi-head self-attention (with a residual) over concat(z_i, a_i);
    decoder per object.

Gumbel-sigmoid: training draws logistic noise from the caller's torch.Generator;
`hard=True` gives exact 0/1 values with straight-through gradients, `hard=False` the soft
relaxation sigmoid((logit + noise) / tau). In eval mode there is no noise: hard models use
logit > 0, soft models sigmoid(logit / tau).
"""
from __future__ import annotations

import math
from dataclasses import asdict, dataclass, fields
from typing import Optional

import torch
import torch.nn as nn

from .features import (ACTION_FEATURES, EFFECT_DIM, FRAMES, IN_FEATURES, action_rows,
                       object_inputs, offsets_onehot)
from .transition import SymbolTransition

KINDS = ("relational", "deepsym", "attentive")
RELATIONS = ("dot", "pairwise", "pairwise-relative")
PAIR_READINGS = ("absolute", "lowered", "capped", "topped")
PAIR_READING_HEIGHTS = {"capped": "pair_cap", "topped": "pair_top"}  # a reading's height: its name in
# RelationalConfig and in a domain's stats (symbolic.extract)
# the pair MLP of "pairwise-relative" sees each object's type and orientation and their offset,
# not where the pair stands: (type_i, quat_i, type_j, quat_j, pos_j - pos_i)
RELATIVE_PAIR_FEATURES = 2 * (2 + 4) + 3


@dataclass
class ModelConfig:
    kind: str = "relational"
    frame: str = "state"           # "state" (action-independent) or "paper" (relative to grasped)
    n_bits: int = 4                # object-symbol bits (the paper's Fig. 4 shows 4-bit symbols)
    hidden: int = 128              # width of the hidden layers of every MLP
    layers: int = 2                # hidden layers per MLP
    tau: float = 1.0               # Gumbel-sigmoid temperature
    hard: bool = True              # straight-through 0/1 (True) or soft relaxation (False)
    ground_z: Optional[float] = None  # table-top height for the "state" frame, if known


@dataclass
class RelationalConfig(ModelConfig):
    kind: str = "relational"
    n_heads: int = 4               # relation heads = binary relations
    d_qk: int = 32                 # query/key size per head (d in Eq. 1)
    d_value: int = 64              # output size of the aggregation MLP, per head in h_i
    relation: str = "dot"          # "dot": the paper's GumbelSigmoid(QK^T/sqrt(d)); "pairwise":
                                   # an MLP over (o_i, o_j, o_j - o_i) per ordered pair (ours);
                                   # "pairwise-relative": the same over the pair's types,
                                   # orientations and offset alone, so that a relation reads
                                   # the same wherever (and however high) the pair stands (ours)
    transition: bool = False       # a symbolic transition head for --symbolic-weight (ours;
                                   # learning.transition); training only, symbols unchanged
    pair_reading: str = "absolute"  # "pairwise" only (ours; an inference choice for scenes taller
                                   # than the training data's, recorded by symbolic.extract in the
                                   # domain it is used with): "absolute" reads each pair where it
                                   # stands; "lowered" as if its lower object stood on the table;
                                   # "capped" lowers only a pair whose lower object stands higher
                                   # than pair_cap, to that height; "topped" lowers a pair whose
                                   # upper object stands higher than pair_top until it stands
                                   # there, its lower object at most onto the table (the pair then
                                   # as tall as pair_top); heights in metres; r(x, x) is read as
                                   # x stands
    pair_cap: float = 0.10         # "capped": the lower object's highest height above the table
                                   # that the training data holds (two blocks, in towers of four)
    pair_top: float = 0.15         # "topped": the upper object's highest height above the table
                                   # that the training data holds (three blocks, in towers of four)


@dataclass
class DeepSymConfig(ModelConfig):
    kind: str = "deepsym"
    n_max: int = 4                 # fixed object slots of the flattened input
    code_bits: int = 0             # scene-code bits; 0 means n_bits * n_max


@dataclass
class AttentiveConfig(ModelConfig):
    kind: str = "attentive"
    n_heads: int = 4               # softmax attention heads
    d_model: int = 128             # width of the attention layer


CONFIGS = {"relational": RelationalConfig, "deepsym": DeepSymConfig, "attentive": AttentiveConfig}


def make_config(kind: str, **overrides) -> ModelConfig:
    if kind not in CONFIGS:
        raise ValueError(f"unknown model kind {kind!r}; expected one of {KINDS}")
    cls = CONFIGS[kind]
    names = {f.name for f in fields(cls)}
    return cls(**{k: v for k, v in overrides.items() if k in names and v is not None})


def mlp(n_in: int, hidden: int, layers: int, n_out: int) -> nn.Sequential:
    dims = [n_in] + [hidden] * layers
    mods: list[nn.Module] = []
    for a, b in zip(dims[:-1], dims[1:]):
        mods += [nn.Linear(a, b), nn.ReLU()]
    mods.append(nn.Linear(dims[-1], n_out))
    return nn.Sequential(*mods)


def gumbel_sigmoid(logits: torch.Tensor, tau: float, hard: bool, training: bool,
                   generator: Optional[torch.Generator] = None) -> torch.Tensor:
    """Binary stochastic units: see the module docstring for the three regimes."""
    if not training:
        return (logits > 0).to(logits.dtype) if hard else torch.sigmoid(logits / tau)
    u = torch.rand(logits.shape, generator=generator, dtype=logits.dtype, device=logits.device)
    u = u.clamp(1e-6, 1 - 1e-6)
    soft = torch.sigmoid((logits + torch.log(u) - torch.log1p(-u)) / tau)
    if not hard:
        return soft
    return (soft > 0.5).to(soft.dtype) + (soft - soft.detach())  # exact 0/1 forward, ST grad


class EffectModel(nn.Module):
    """Shared parts: config, normalisation buffers, input building, prediction in metres."""

    def __init__(self, config: ModelConfig):
        super().__init__()
        if config.frame not in FRAMES:
            raise ValueError(f"unknown frame {config.frame!r}; expected one of {FRAMES}")
        self.config = config
        self.register_buffer("in_mean", torch.zeros(IN_FEATURES))
        self.register_buffer("in_std", torch.ones(IN_FEATURES))
        self.register_buffer("eff_mean", torch.zeros(EFFECT_DIM))
        self.register_buffer("eff_std", torch.ones(EFFECT_DIM))

    def set_normaliser(self, stats: dict) -> None:
        for name in ("in_mean", "in_std", "eff_mean", "eff_std"):
            getattr(self, name).copy_(torch.as_tensor(stats[name], dtype=torch.float32))

    def normaliser(self) -> dict:
        return {k: getattr(self, k).clone() for k in ("in_mean", "in_std", "eff_mean", "eff_std")}

    def inputs(self, obj, mask, action):
        """Normalised frame features (B, N, 9), zero on padded rows."""
        x = object_inputs(obj, mask, action, self.config.frame, self.config.ground_z)  # (B, N, 9)
        x = (x - self.in_mean) / self.in_std  # (B, N, 9)
        return x * mask.unsqueeze(-1).to(x.dtype)  # (B, N, 9)

    def gs(self, logits, generator, noisy: bool | None = None):
        """Gumbel-sigmoid of the logits; noise in training mode unless `noisy` says otherwise."""
        noisy = self.training if noisy is None else noisy
        return gumbel_sigmoid(logits, self.config.tau, self.config.hard, noisy, generator)

    def normalise_effect(self, effect):
        return (effect - self.eff_mean) / self.eff_std

    @torch.no_grad()
    def predict(self, obj, mask, action) -> torch.Tensor:
        """Effects in metres (B, N, 6), deterministic; padded rows zero."""
        was = self.training
        self.eval()
        out = self(obj, mask, action) * self.eff_std + self.eff_mean  # (B, N, 6)
        self.train(was)
        return out * mask.unsqueeze(-1).to(out.dtype)

    def symbol_logits(self, obj, mask, action):
        """(object-bit logits (B, N, n_bits) or None, relation logits (B, H, N, N) or None)."""
        raise NotImplementedError


def check_pair_reading(config) -> None:
    """ValueError unless config.pair_reading is known and, unless "absolute", the relation is
    "pairwise" in the "state" frame (where feature 4 is the height above the table)."""
    reading = getattr(config, "pair_reading", "absolute")
    if reading not in PAIR_READINGS:
        raise ValueError(f"unknown pair reading {reading!r}; expected one of {PAIR_READINGS}")
    if reading != "absolute" and (getattr(config, "relation", None) != "pairwise"
                                  or config.frame != "state"):
        raise ValueError(f"the {reading!r} pair reading needs a relational model with "
                         "--relation pairwise in the state frame")


class RelationalDeepSym(EffectModel):
    def __init__(self, config: RelationalConfig):
        super().__init__(config)
        c = config
        if c.relation not in RELATIONS:
            raise ValueError(f"unknown relation {c.relation!r}; expected one of {RELATIONS}")
        check_pair_reading(c)
        self.encoder = mlp(IN_FEATURES, c.hidden, c.layers, c.n_bits)
        if c.relation == "dot":
            self.attention = mlp(IN_FEATURES, c.hidden, c.layers, 2 * c.n_heads * c.d_qk)
        elif c.relation == "pairwise":
            self.pair = mlp(3 * IN_FEATURES, c.hidden, c.layers, c.n_heads)
        else:
            self.pair = mlp(RELATIVE_PAIR_FEATURES, c.hidden, c.layers, c.n_heads)
        self.value = mlp(c.n_bits + ACTION_FEATURES, c.hidden, c.layers, c.d_value)
        self.decoder = mlp(c.n_heads * c.d_value, c.hidden, c.layers, EFFECT_DIM)
        if c.transition:
            self.transition = SymbolTransition(c.n_bits, c.n_heads, ACTION_FEATURES, c.hidden, mlp)

    def symbol_logits(self, obj, mask, action):
        c = self.config
        x = self.inputs(obj, mask, action)  # (B, N, 9)
        B, N, _ = x.shape
        if c.relation == "pairwise":
            xi = x[:, :, None, :].expand(B, N, N, x.shape[-1])  # (B, N, N, 9) row object i
            xj = x[:, None, :, :].expand(B, N, N, x.shape[-1])  # (B, N, N, 9) column object j
            if c.pair_reading != "absolute":  # the pair moved down together
                xi, xj = self.lowered_pair_inputs(xi, xj)
            rel = self.pair(torch.cat([xi, xj, xj - xi], dim=-1))  # (B, N, N, H)
            return self.encoder(x), rel.permute(0, 3, 1, 2)  # (B, N, n_bits), (B, H, N, N)
        if c.relation == "pairwise-relative":
            pose = torch.cat([x[..., 0:2], x[..., 5:9]], dim=-1)  # (B, N, 6) type, orientation
            pi = pose[:, :, None, :].expand(B, N, N, 6)  # (B, N, N, 6)
            pj = pose[:, None, :, :].expand(B, N, N, 6)  # (B, N, N, 6)
            offset = x[:, None, :, 2:5] - x[:, :, None, 2:5]  # (B, N, N, 3) pos_j - pos_i
            rel = self.pair(torch.cat([pi, pj, offset], dim=-1))  # (B, N, N, H)
            return self.encoder(x), rel.permute(0, 3, 1, 2)  # (B, N, n_bits), (B, H, N, N)
        qk = self.attention(x).view(B, N, 2, c.n_heads, c.d_qk)  # (B, N, 2, H, d)
        q = qk[:, :, 0].transpose(1, 2)  # (B, H, N, d)
        k = qk[:, :, 1].transpose(1, 2)  # (B, H, N, d)
        rel = q @ k.transpose(-1, -2) / math.sqrt(c.d_qk)  # (B, H, N, N)
        return self.encoder(x), rel  # (B, N, n_bits), (B, H, N, N)

    def lowered_pair_inputs(self, xi, xj):
        """The pair inputs (B, N, N, 9) of row and column objects, normalised, with their heights
        moved down as `pair_reading` says; the heights are read in metres above the table (the
        inputs' own units are normalised), and an object with itself is left where it stands."""
        c = self.config
        std, mean = self.in_std[4], self.in_mean[4]
        zi, zj = xi[..., 4] * std + mean, xj[..., 4] * std + mean  # (B, N, N) metres above the table
        low, high = torch.minimum(zi, zj), torch.maximum(zi, zj)  # (B, N, N)
        if c.pair_reading == "lowered":
            drop = low  # the lower object onto the table
        elif c.pair_reading == "capped":
            drop = (low - c.pair_cap).clamp(min=0.0)  # the lower object down to pair_cap
        else:  # "topped"
            drop = (high - c.pair_top).clamp(min=0.0)  # the upper object down to pair_top
        N = xi.shape[1]
        drop = drop * (1 - torch.eye(N, dtype=xi.dtype, device=xi.device))  # r(x, x): x as it stands
        zi, zj = zi - drop, zj - drop  # the offset is unchanged, except where "topped" ...
        if c.pair_reading == "topped":  # ... would put the lower object below the table: it
            zi, zj = zi.clamp(min=0.0), zj.clamp(min=0.0)  # rests on it, the pair as tall as pair_top
        xi, xj = xi.clone(), xj.clone()
        xi[..., 4], xj[..., 4] = (zi - mean) / std, (zj - mean) / std
        return xi, xj

    def sample_symbols(self, obj, mask, action, generator=None, deterministic=False):
        """Gumbel-sigmoid samples of the symbols (no noise in eval mode or with
        `deterministic`), zero on padded objects: (bits (B, N, n_bits), relations (B, H, N, N))."""
        noisy = self.training and not deterministic
        m = mask.to(obj.dtype)  # (B, N)
        bit_logits, rel_logits = self.symbol_logits(obj, mask, action)
        z = self.gs(bit_logits, generator, noisy) * m[..., None]  # (B, N, n_bits)
        pair = m[:, None, :, None] * m[:, None, None, :]  # (B, 1, N, N)
        return z, self.gs(rel_logits, generator, noisy) * pair  # (B, N, n_bits), (B, H, N, N)

    def decode(self, z, A, mask, action):
        B, N = mask.shape
        v = self.value(torch.cat([z, action_rows(action, mask)], dim=-1))  # (B, N, d_value)
        h = torch.einsum("bhij,bjd->bihd", A, v).reshape(B, N, -1)  # (B, N, H*dv)
        return self.decoder(h)  # (B, N, 6)

    def forward(self, obj, mask, action, generator=None):
        z, A = self.sample_symbols(obj, mask, action, generator)
        return self.decode(z, A, mask, action)

    def transition_logits(self, z, A, mask, action):
        """The transition head's logits of the post-state symbols (learning.transition)."""
        return self.transition(z, A, action_rows(action, mask), mask)


class DeepSym(EffectModel):
    def __init__(self, config: DeepSymConfig):
        super().__init__(config)
        c = config
        self.code_bits = c.code_bits or c.n_bits * c.n_max
        self.encoder = mlp(c.n_max * (IN_FEATURES + 1), c.hidden, c.layers, self.code_bits)
        self.decoder = mlp(self.code_bits + 6, c.hidden, c.layers, c.n_max * EFFECT_DIM)

    def _slots(self, obj, mask, action):
        """Pad to n_max and order slots [grasped, target, rest (original order), padding]."""
        n_max = self.config.n_max
        B, N, _ = obj.shape
        if N > n_max:
            raise ValueError(f"DeepSym was built for at most {n_max} objects, got {N}")
        x = self.inputs(obj, mask, action)  # (B, N, 9)
        x = torch.cat([x, x.new_zeros(B, n_max - N, x.shape[-1])], dim=1)  # (B, n_max, 9)
        ms = torch.cat([mask, mask.new_zeros(B, n_max - N)], dim=1)  # (B, n_max)
        idx = torch.arange(n_max, device=obj.device)[None, :]  # (1, n_max)
        key = torch.where(ms, 2, 3)  # rest 2, padding 3
        key = torch.where(idx == action[:, 2:3], torch.ones_like(key), key)  # target 1
        key = torch.where(idx == action[:, 0:1], torch.zeros_like(key), key)  # grasped 0
        perm = torch.sort(key, dim=1, stable=True).indices  # (B, n_max)
        xs = x.gather(1, perm[..., None].expand_as(x))  # (B, n_max, 9)
        mss = ms.gather(1, perm).to(x.dtype)  # (B, n_max)
        return torch.cat([xs, mss[..., None]], dim=-1), perm  # (B, n_max, 10), (B, n_max)

    def scene_logits(self, obj, mask, action):
        slots, perm = self._slots(obj, mask, action)
        return self.encoder(slots.flatten(1)), perm  # (B, code_bits), (B, n_max)

    def symbol_logits(self, obj, mask, action):
        return None, None  # the code is per scene, not per object

    def forward(self, obj, mask, action, generator=None):
        B, N, _ = obj.shape
        logits, perm = self.scene_logits(obj, mask, action)
        code = self.gs(logits, generator)  # (B, code_bits)
        out = self.decoder(torch.cat([code, offsets_onehot(action)], dim=-1))  # (B, n_max*6)
        out = out.view(B, self.config.n_max, EFFECT_DIM)  # (B, n_max, 6) in slot order
        inv = torch.argsort(perm, dim=1)  # (B, n_max)
        out = out.gather(1, inv[..., None].expand_as(out))  # (B, n_max, 6) in object order
        return out[:, :N]  # (B, N, 6)


class AttentiveDeepSym(EffectModel):
    def __init__(self, config: AttentiveConfig):
        super().__init__(config)
        c = config
        if c.d_model % c.n_heads:
            raise ValueError("d_model must be divisible by n_heads")
        self.encoder = mlp(IN_FEATURES, c.hidden, c.layers, c.n_bits)
        self.embed = nn.Linear(c.n_bits + ACTION_FEATURES, c.d_model)
        self.qkv = nn.Linear(c.d_model, 3 * c.d_model)
        self.proj = nn.Linear(c.d_model, c.d_model)
        self.decoder = mlp(c.d_model, c.hidden, c.layers, EFFECT_DIM)

    def symbol_logits(self, obj, mask, action):
        return self.encoder(self.inputs(obj, mask, action)), None  # (B, N, n_bits)

    def forward(self, obj, mask, action, generator=None):
        c = self.config
        B, N, _ = obj.shape
        bit_logits, _ = self.symbol_logits(obj, mask, action)
        z = self.gs(bit_logits, generator) * mask[..., None].to(obj.dtype)  # (B, N, n_bits)
        u = self.embed(torch.cat([z, action_rows(action, mask)], dim=-1))  # (B, N, D)
        dh = c.d_model // c.n_heads
        qkv = self.qkv(u).view(B, N, 3, c.n_heads, dh).permute(2, 0, 3, 1, 4)  # (3, B, H, N, dh)
        q, k, v = qkv[0], qkv[1], qkv[2]  # (B, H, N, dh)
        att = q @ k.transpose(-1, -2) / math.sqrt(dh)  # (B, H, N, N)
        att = att.masked_fill(~mask[:, None, None, :], float("-inf")).softmax(-1)  # (B, H, N, N)
        o = (att @ v).transpose(1, 2).reshape(B, N, c.d_model)  # (B, N, D)
        return self.decoder(u + self.proj(o))  # (B, N, 6)


MODELS = {"relational": RelationalDeepSym, "deepsym": DeepSym, "attentive": AttentiveDeepSym}


def build_model(config) -> EffectModel:
    """A model from its config (a ModelConfig or the dict saved in a checkpoint)."""
    if isinstance(config, dict):
        config = dict(config)
        kind = config.pop("kind", None)
        config = make_config(kind, **config)
    return MODELS[config.kind](config)


def config_dict(config: ModelConfig) -> dict:
    return asdict(config)


def init_weights(model: nn.Module, generator: torch.Generator) -> nn.Module:
    """Re-draw every Linear layer as PyTorch's default init does, from `generator` alone."""
    for mod in model.modules():
        if isinstance(mod, nn.Linear):
            nn.init.kaiming_uniform_(mod.weight, a=math.sqrt(5), generator=generator)
            bound = 1 / math.sqrt(mod.in_features)
            nn.init.uniform_(mod.bias, -bound, bound, generator=generator)
    return model
