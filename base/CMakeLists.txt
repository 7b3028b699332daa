# The bottom of the house: angles and frames, source locations and input
# errors, the deterministic random stream. Uses nothing of the project's.
vh_module(base PUBLIC glm::glm)
