#!/bin/sh
# 18-prefetch-bodies: b2Island::Solve's first loop asks the memory system for the
# body a few places ahead (every cache line of its 344-byte record) while it works on
# this one. The island holds its bodies as an array of pointers to records scattered
# by the block allocator; with patches 15-17 that loop is the one pass over a grain's
# record per step, and on a large specimen its first touch of each record was a third
# of the loop (perf, 183k bodies: the load of m_sweep.c). A prefetch changes no value.
# Usage: 18-prefetch-bodies.sh BOX2D_SOURCE_DIR
set -eu
dir=$1
island_cpp=$dir/src/dynamics/b2_island.cpp

perl -0pi -e 's|(\t// Integrate velocities and apply damping. Initialize the body state.\n\tfor \(int32 i = 0; i < m_bodyCount; \+\+i\)\n\t\{\n\t\tb2Body\* b = m_bodies\[i\];\n)|$1#if defined(__GNUC__) // porebox patch 18\n\t\tif (i + 6 < m_bodyCount)\n\t\t{\n\t\t\tconst char* ahead = reinterpret_cast<const char*>(m_bodies[i + 6]);\n\t\t\tfor (int32 line = 0; line < int32(sizeof(b2Body)); line += 64)\n\t\t\t{\n\t\t\t\t__builtin_prefetch(ahead + line, 1);\n\t\t\t}\n\t\t\t__builtin_prefetch(ahead + sizeof(b2Body) - 1, 1); // the record need not start a line\n\t\t}\n#endif\n|' "$island_cpp"

[ "$(grep -c 'porebox patch 18' "$island_cpp")" = 1 ]
