"""From a trained model to symbols, lifted operators and PDDL.

- ``symbolic.symbols``   predicates ``b<i>`` / ``r<h>``, literals, quantified effects (print PDDL)
- ``symbolic.dataset``   ``SymbolicDataset`` (symbols.npz), validation, summary statistics
- ``symbolic.operators`` decision-tree operator learning, ``apply_operators`` / ``predict``
- ``symbolic.pddl``      unified-planning domain, PDDL / PPDDL writers, problems, planners
- ``symbolic.extract``   ``python -m symbolic.extract``: model + data -> domain folder
"""
