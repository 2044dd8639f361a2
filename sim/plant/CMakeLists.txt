# sim/plant/: the boom's forward dynamics coupled both ways to the 7-DOF truck, with
# fixed-step RK4 and adaptive Dormand-Prince 5(4) integrators. Desktop code, but
# fixed sizes and no heap in advance().
boomrt_sim_library(plant LINKS boomrt::core)
