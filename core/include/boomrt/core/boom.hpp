#pragma once
// Everything about the boom's dynamics in one include.
#include "boomrt/core/base_motion.hpp"
#include "boomrt/core/base_wrench.hpp"
#include "boomrt/core/coriolis.hpp"
#include "boomrt/core/crba.hpp"
#include "boomrt/core/data.hpp"
#include "boomrt/core/energy.hpp"
#include "boomrt/core/forward_dynamics.hpp"
#include "boomrt/core/kinematics.hpp"
#include "boomrt/core/model.hpp"
#include "boomrt/core/rnea.hpp"
