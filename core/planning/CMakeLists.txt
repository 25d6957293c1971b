# The planners: the likelihoods (Eq. 1-12), the priority (Eq. 13-16), the MDP and backward
# induction (Eq. 17-20), musb-belief, and how the robot drives and sweeps a room. No Qt.
musb_core_library(musb_planning LINKS musb_model)
