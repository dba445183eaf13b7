"""Arbitrators that consult an expert network (IDA's goal-conditioned Q): above the arbitrators, pilots and networks they use.

The arbitrator registry names them as built-ins and imports them when first named
(`arbitrators/registry.py`), so `arbitrators` itself never imports a network.
"""
