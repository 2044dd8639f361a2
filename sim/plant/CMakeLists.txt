# sim/plant/: the boom's forward dynamics coupled both ways to the 7-DOF truck, with
# fixed-step RK4 and adaptive Dormand-Prince 5(4) integrators. Desktop code, but
# fixed sizes and no heap in advance().
file(GLOB BOOMRT_PLANT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(boomrt_plant STATIC ${BOOMRT_PLANT_SOURCES})
add_library(boomrt::plant ALIAS boomrt_plant)
target_include_directories(boomrt_plant PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(boomrt_plant PUBLIC boomrt::core)
boomrt_strict(boomrt_plant)
