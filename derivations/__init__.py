"""The content of brushsym: one module per part of the paper, each registering
its claims, definitions and kernels in :data:`brushsym.verification.claims.REGISTRY`.
Modules are loaded in name order."""
