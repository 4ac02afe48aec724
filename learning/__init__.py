"""Relational DeepSym and its baselines: models, training, evaluation (see learning/README.md).

For symbolic/: `learning.checkpoint.load_model(path) -> (model, meta)` and
`learning.symbols.encode(model, obj, mask, action=None) -> (bits, relations)`.
"""
