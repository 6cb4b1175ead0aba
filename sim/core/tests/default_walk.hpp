// Written by make_default_walk.py (do not edit): Simulation()'s default walk as CoreWalk
// hands it to the core (sim/core/walk.py).
// clang-format off
#pragma once

#include <cmath>

namespace default_walk {
constexpr const char* FOOT_FRAMES[] = {"L1_foot", "L2_foot", "L3_foot", "R1_foot", "R2_foot", "R3_foot"};
constexpr const char* LEG_NAMES[] = {"L1", "L2", "L3", "R1", "R2", "R3"};
constexpr double SINGULAR_TOLERANCE = 1e-05;
constexpr int N_LEGS = 6;
constexpr double R = 0.3333333333333333, T_SWING = 0.25;
constexpr double TRANSFORMED_PHASES[] = {0.08333333333333333, 0.49999999999999994, 0.9166666666666666, 0.75, 1.1666666666666665, 0.25};
constexpr double GENERATOR_TIME = 0.0;
constexpr double STRIDE_LENGTH = 0.012, LIFT_HEIGHT = 0.004;
constexpr double TOUCHDOWN_SLOPE = 0.0, TOUCHDOWN_DEPTH = 3e-05;
constexpr double STANCE_WIDTH = 0.014, BODY_HEIGHT = 0.008;
constexpr double ATTACHMENT_POINTS[] = {0.017, 0.0025, 0.0, 0.003, 0.0025, 0.0, -0.011, 0.0025, 0.0, 0.017, -0.0025, 0.0, 0.003, -0.0025, 0.0, -0.011, -0.0025, 0.0};  // 6 x 3, row-major
constexpr double SIDES[] = {1.0, 1.0, 1.0, -1.0, -1.0, -1.0};
constexpr double STROKE_SHIFTS[] = {0.0, -0.0025, -0.0055, 0.0, -0.0025, -0.0055};
constexpr double KP = 10000.0, KD = 100.0;
constexpr double LEG_MASS = 1.460000000000003e-05, BODY_MASS = 0.0008724;
constexpr const char* GRAVITY_COMPENSATION = "always";
constexpr double TOTAL_MASS = 0.0009600000000000001, GRAVITY = 9.81;
constexpr double BODY_INERTIA[] = {2.7262499999999745e-09, 0.0, 0.0, 0.0, 3.782399249999999e-07, 0.0, 0.0, 0.0, 3.782399249999999e-07};  // 3 x 3, row-major
constexpr const char* FEEDFORWARD = "model", *MASS_MODE = "total", *INERTIA_MODE = "composite";
constexpr double LENGTH_SCALE = 0.02;
constexpr const char* SVD_DROP = "most_negative";
constexpr double GROUND_HEIGHT = 0.0;
constexpr const char* SCHEME = "semi_implicit", *DYNAMICS = "exact";
constexpr bool LOCATE_TOUCHDOWN = true;
constexpr double CONTACT_TOLERANCE = 1e-09;
constexpr double DT = 0.0001;
constexpr double Q[] = {0.0, 0.0, 0.008, 0.0, 0.0, 0.0, 1.0, -0.0, 0.6933985369741656, 1.8439896150258408, -0.15603449562382454, 0.6865846021598266, 1.8237184002923184, -0.3331865504872789, 0.6597051354630814, 1.7465197009183502, -0.0, 0.6933985369741656, 1.8439896150258408, -0.15603449562382454, 0.6865846021598266, 1.8237184002923184, -0.3331865504872789, 0.6597051354630814, 1.7465197009183502};
constexpr double V[] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
constexpr bool IN_CONTACT[] = {true, true, true, true, true, true};
constexpr double ANCHORS[] = {0.017, 0.0165, 0.0, 0.000500000000000003, 0.016500000000000004, 0.0, -0.016499999999999997, 0.0165, 0.0, 0.017, -0.0165, 0.0, 0.000500000000000003, -0.016500000000000004, 0.0, -0.016499999999999997, -0.0165, 0.0};  // 6 x 3, row-major
}  // namespace default_walk
