"""From a trained model to symbols, lifted operators and PDDL.

- ``symbolic.symbols``   predicates ``b<i>`` / ``r<h>``, literals, quantified effects (print PDDL)
- ``symbolic.dataset``   ``SymbolicDataset`` (symbols.npz), validation, summary statistics
- ``symbolic.operators`` ``Operator`` / ``OperatorSet`` (operators.json), action kinds, names
- ``symbolic.learn``     decision-tree operator learning (``learn_operators``)
- ``symbolic.features``  the literals the trees split on, atom changes
- ``symbolic.cart``      the CART tree (simplest split on ties, merged siblings)
- ``symbolic.successor`` the successor function: ``predict`` / ``apply_operators`` / ``exact_match``
- ``symbolic.evaluation`` scoring operators on held-out transitions (exact match, domain size, strict holdout)
- ``symbolic.grounding``  learned symbols vs the simulator's predicates (scores, heatmap)
- ``symbolic.scoring``   ``score_domain``: one learned domain's exact match, size and grounding
- ``symbolic.pddl``      unified-planning domain and problems, PDDL / PPDDL readers and writers
- ``symbolic.extract``   ``python -m symbolic.extract``: model + data -> domain folder
"""
