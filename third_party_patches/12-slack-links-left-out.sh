#!/bin/sh
# 12-slack-links-left-out: the velocity iterations leave out a rigid, tension-only
# distance joint (no spring, no minimum: patch 10) that is too slack to tauten within
# the step, whatever the iterations do to its bodies' velocities. Its impulse would be
# zero in every iteration, so leaving it out gives the same velocities.
#
# Why a bound exists: with only such joints in an island (and no contacts: proximity
# mode, patch 07) the velocity iterations are projected Gauss-Seidel on the impulses
# lambda >= 0 of the quadratic  f = 1/2 |v(lambda)|_M^2 + sum_j bias_j lambda_j,  with
# bias_j = max(0, C_j)/h >= 0, each joint's update minimising f exactly in its own
# lambda. So f never grows, and 1/2 |v|_M^2 <= f <= f after the warm start:
#     sum_i m_i |v_i|^2 + I_i w_i^2  <=  E = that sum after the warm start + 2 sum_j bias_j lambda_j
# at every iteration, hence |v_i| <= sqrt(E / m_i) and |w_i| <= sqrt(E / I_i). A joint
# with no accumulated impulse whose bias (slack / h) exceeds the largest possible
# closing speed of its anchors never gets an impulse. E is summed over the joints'
# bodies (each counted once per joint: a larger E, still a bound); bodies the solver
# does not move (static, kinematic; no rotation with fixed rotation) count their own
# speed. A 1% margin covers rounding. Islands with any other joint or contact keep the
# stock loop.
# For porebox's ring at rest about half the links are slack by > 0.1 mm (closing
# speed needed: 50 m/s at dt = 2e-6 s; the bound is a few m/s).
# Usage: 12-slack-links-left-out.sh BOX2D_SOURCE_DIR
set -eu
dir=$1
joint_h=$dir/include/box2d/b2_distance_joint.h
joint_cpp=$dir/src/dynamics/b2_distance_joint.cpp
island_cpp=$dir/src/dynamics/b2_island.cpp

perl -0pi -e 's|(\tvoid GetSolverState\(double s\[3\]\) const)|\t/// porebox patch 12: rigid (no spring) with no minimum length (patch 10).\n\tbool IsRigidTensionOnly() const { return m_stiffness == 0.0 \&\& m_minLength <= b2_linearSlop; }\n\t/// porebox patch 12: this joint'"'"'s share of the energy bound E, after the warm start.\n\tdouble SolverEnergyBound(const b2SolverData\& data) const;\n\t/// porebox patch 12: no impulse this step if no body exceeds the speeds E allows.\n\tbool StaysSlack(const b2SolverData\& data, double energyBound) const;\n\n$1|' "$joint_h"

cat >> "$joint_cpp" <<'EOC'

// porebox patch 12 (see third_party_patches/12-slack-links-left-out.sh)
double b2DistanceJoint::SolverEnergyBound(const b2SolverData& data) const
{
	double e = 0.0;
	if (m_invMassA > 0.0) e += b2Dot(data.velocities[m_indexA].v, data.velocities[m_indexA].v) / m_invMassA;
	if (m_invIA > 0.0) e += data.velocities[m_indexA].w * data.velocities[m_indexA].w / m_invIA;
	if (m_invMassB > 0.0) e += b2Dot(data.velocities[m_indexB].v, data.velocities[m_indexB].v) / m_invMassB;
	if (m_invIB > 0.0) e += data.velocities[m_indexB].w * data.velocities[m_indexB].w / m_invIB;
	const double bias = b2Max(0.0, m_maxLength - m_currentLength) * data.step.inv_dt;
	return e + 2.0 * bias * m_upperImpulse;
}

bool b2DistanceJoint::StaysSlack(const b2SolverData& data, double energyBound) const
{
	if (m_upperImpulse != 0.0 || m_currentLength >= m_maxLength)
	{
		return false;
	}
	// The largest speed of an anchor: |v| + |w| |r|, each bounded by E or, for what the
	// solver cannot change, its own value.
	const b2Velocity& a = data.velocities[m_indexA];
	const b2Velocity& b = data.velocities[m_indexB];
	const double vA = m_invMassA > 0.0 ? b2Sqrt(energyBound * m_invMassA) : a.v.Length();
	const double wA = m_invIA > 0.0 ? b2Sqrt(energyBound * m_invIA) : b2Abs(a.w);
	const double vB = m_invMassB > 0.0 ? b2Sqrt(energyBound * m_invMassB) : b.v.Length();
	const double wB = m_invIB > 0.0 ? b2Sqrt(energyBound * m_invIB) : b2Abs(b.w);
	const double closing = vA + wA * m_rA.Length() + vB + wB * m_rB.Length();
	return (m_maxLength - m_currentLength) * data.step.inv_dt > 1.01 * closing;
}
EOC

perl -0pi -e 's|(\tprofile->solveInit = timer.GetMilliseconds\(\);\n\n\t// Solve velocity constraints\n\ttimer.Reset\(\);\n\tfor \(int32 i = 0; i < step.velocityIterations; \+\+i\)\n\t\{\n\t\tfor \(int32 j = 0; j < )m_jointCount(; \+\+j\)\n\t\t\{\n\t\t\t)m_joints(\[j\]->SolveVelocityConstraints\(solverData\);\n\t\t\}\n\n\t\tcontactSolver.SolveVelocityConstraints\(\);\n\t\}\n)|\t// porebox patch 12: leave out the tension-only links that stay slack whatever the\n\t// iterations do (third_party_patches/12-slack-links-left-out.sh).\n\tb2Joint** velocityJoints = m_joints;\n\tint32 velocityJointCount = m_jointCount;\n\tbool eligible = m_contactCount == 0 \&\& m_jointCount > 0 \&\& step.velocityIterations > 0;\n\tdouble energyBound = 0.0;\n\tfor (int32 j = 0; eligible \&\& j < m_jointCount; ++j)\n\t{\n\t\tconst b2Joint* joint = m_joints[j];\n\t\teligible = joint->GetType() == e_distanceJoint \&\& static_cast<const b2DistanceJoint*>(joint)->IsRigidTensionOnly();\n\t\tif (eligible) energyBound += static_cast<const b2DistanceJoint*>(joint)->SolverEnergyBound(solverData);\n\t}\n\tif (eligible)\n\t{\n\t\tvelocityJoints = (b2Joint**)m_allocator->Allocate(m_jointCount * sizeof(b2Joint*));\n\t\tvelocityJointCount = 0;\n\t\tfor (int32 j = 0; j < m_jointCount; ++j)\n\t\t{\n\t\t\tif (static_cast<const b2DistanceJoint*>(m_joints[j])->StaysSlack(solverData, energyBound) == false)\n\t\t\t{\n\t\t\t\tvelocityJoints[velocityJointCount++] = m_joints[j];\n\t\t\t}\n\t\t}\n\t}\n\n$1velocityJointCount$2velocityJoints$3\tif (velocityJoints != m_joints)\n\t{\n\t\tm_allocator->Free(velocityJoints);\n\t}\n|' "$island_cpp"

grep -q 'include "box2d/b2_distance_joint.h"' "$island_cpp" || sed -i 's|#include "box2d/b2_joint.h"|#include "box2d/b2_joint.h"\n#include "box2d/b2_distance_joint.h"|' "$island_cpp"
grep -q 'include "box2d/b2_distance_joint.h"' "$island_cpp"
grep -q 'bool IsRigidTensionOnly() const' "$joint_h"
grep -q 'velocityJoints\[j\]->SolveVelocityConstraints(solverData);' "$island_cpp"
[ "$(grep -c 'porebox patch 12' "$joint_cpp")" = 1 ]
