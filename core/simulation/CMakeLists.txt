# The paper's simulation: the world, the simulated residents and robot, the strategies that drive
# it (the planners above, the walks, the oracle), the generated homes, the experiment. No Qt.
musb_core_library(musb_simulation LINKS musb_planning)
