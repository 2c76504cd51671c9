"""Training of the LLC: the recipe (recipe.py) and what runs it.

`env` (the vectorized training environment on `terrain`, with `rewards` and the
`curriculum`), `symmetry` (mirrored mini-batches), `teacher` (PPO), `student` (DAgger, with
`distillation` and the second teacher of `labellers`), `told` (a teacher told one joint
friction), `runs` (run folders, exports, metadata) and `pipeline` (the recipe's stages in
order).
"""
