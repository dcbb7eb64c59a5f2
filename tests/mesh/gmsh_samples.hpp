// Small Gmsh files written by the tests themselves (one per supported version).
#pragma once

#include <string>

namespace softafford::mesh_test {

/// Version 1: two positively oriented tets (volumes 1/6 and 1/3), non-contiguous ids, an
/// unused node 99, and a line element that is skipped.
inline const std::string kMsh1TwoTets =
    "$NOD\n"
    "6\n"
    "10 0 0 0\n"
    "20 1 0 0\n"
    "30 0 1 0\n"
    "99 5 5 5\n"
    "40 0 0 1\n"
    "50 1 1 1\n"
    "$ENDNOD\n"
    "$ELM\n"
    "3\n"
    "1 4 1 1 4 10 20 30 40\n"
    "2 4 1 1 4 20 30 40 50\n"
    "3 1 1 1 2 10 20\n"
    "$ENDELM\n";

/// Version 2.2: a planar unit square of two triangles, with a point and a line element and a
/// $PhysicalNames section to skip; non-contiguous ids.
inline const std::string kMsh22Square =
    "$MeshFormat\n"
    "2.2 0 8\n"
    "$EndMeshFormat\n"
    "$PhysicalNames\n"
    "1\n"
    "2 1 \"sheet\"\n"
    "$EndPhysicalNames\n"
    "$Nodes\n"
    "4\n"
    "3 0 0 0\n"
    "7 1 0 0\n"
    "8 1 1 0\n"
    "12 0 1 0\n"
    "$EndNodes\n"
    "$Elements\n"
    "4\n"
    "1 15 2 0 1 3\n"
    "2 1 2 0 1 3 7\n"
    "3 2 2 0 1 3 7 8\n"
    "4 2 2 0 1 3 8 12\n"
    "$EndElements\n";

/// Version 4.1: the two tets of kMsh1TwoTets in three node blocks (one parametric), with a
/// point, a boundary triangle and an $Entities section.
inline const std::string kMsh41TwoTets =
    "$MeshFormat\n"
    "4.1 0 8\n"
    "$EndMeshFormat\n"
    "$Entities\n"
    "1 0 0 1\n"
    "1 0 0 0 0\n"
    "1 0 0 0 1 1 1 0 0\n"
    "$EndEntities\n"
    "$Nodes\n"
    "3 5 10 50\n"
    "0 1 0 1\n"
    "10\n"
    "0 0 0\n"
    "1 1 1 2\n"
    "20\n"
    "30\n"
    "1 0 0 0.5\n"
    "0 1 0 0.7\n"
    "3 1 0 2\n"
    "40 50\n"
    "0 0 1\n"
    "1 1 1\n"
    "$EndNodes\n"
    "$Elements\n"
    "3 4 1 4\n"
    "0 1 15 1\n"
    "1 10\n"
    "2 1 2 1\n"
    "2 10 20 30\n"
    "3 1 4 2\n"
    "3 10 20 30 40\n"
    "4 20 30 40 50\n"
    "$EndElements\n";

}  // namespace softafford::mesh_test
