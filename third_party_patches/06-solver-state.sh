#!/bin/sh
# 06-solver-state: read and set the solver state Box2D carries from one step to the
# next, so a checkpoint can hold it and a resumed run can continue bit for bit:
#  - a distance joint's accumulated impulses (m_impulse, m_lowerImpulse,
#    m_upperImpulse: the warm start of the next step's joint solve);
#  - the world's m_inv_dt0 (the previous step's 1/dt: warm starts are scaled by
#    dt / dt_previous, and a new world has 0 there, which would drop them).
# Accessors only; nothing in Box2D's behaviour changes.
# Usage: 06-solver-state.sh BOX2D_SOURCE_DIR
set -eu
dir=$1
joint_h=$dir/include/box2d/b2_distance_joint.h
world_h=$dir/include/box2d/b2_world.h
perl -0pi -e 's|(\t/// Dump joint to dmLog\n\tvoid Dump\(\) override;\n)|\t/// porebox patch 06: accumulated impulses (warm start), for checkpoints.\n\tvoid GetSolverState(double s[3]) const { s[0] = m_impulse; s[1] = m_lowerImpulse; s[2] = m_upperImpulse; }\n\tvoid SetSolverState(const double s[3]) { m_impulse = s[0]; m_lowerImpulse = s[1]; m_upperImpulse = s[2]; }\n\n$1|' "$joint_h"
perl -0pi -e 's|(\t/// Dump the world into the log file\.)|\t/// porebox patch 06: the previous step\x27s inverse time step (scales warm starts).\n\tdouble GetInverseDt0() const { return m_inv_dt0; }\n\tvoid SetInverseDt0(double inv_dt0) { m_inv_dt0 = inv_dt0; }\n\n$1|' "$world_h"
grep -q 'porebox patch 06' "$joint_h"
grep -q 'porebox patch 06' "$world_h"
