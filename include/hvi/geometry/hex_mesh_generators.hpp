#pragma once
// Hexahedral meshes of the deck's shapes (docs/design.md "Layers", thesis 4.4.2). Every generator
// builds its blocks so that shared nodes are one node by construction (no tolerance search), and
// every element has positive Jacobians at its 8 corners. `spacing` is the target element edge.
//
//   box              structured nx x ny x nz, n = max(1, round(edge / spacing)); with a grading
//                    (thesis 4.4.2 bias), along each axis of ratio r > 1 the element edge is
//                    `spacing` on both sides of the grading centre (a node plane lies on it) and
//                    grows outwards by a factor q >= 1 per element, solved per side so the edges end
//                    on the box's faces, with the element count whose q comes closest to r
//   cylinder         O-grid ("butterfly") section: a square core plus 4 blocks out to the circle, so
//                    no element is wedge-shaped on the axis; extruded along `axis` from `base`
//   tube             (cylinder with inner_radius > 0) radial x circumferential x axial
//   sphere           cubed sphere: a central cube plus 6 blocks out to the sphere
//   revolved         the cylinder's O-grid in every axial slab, scaled to the profile's radius; the
//                    radius is held at least kRevolvedMinRadiusFraction x min(spacing, largest radius)
//                    so a pointed tip ends in a small flat face instead of collapsed elements
//   plate_with_hole  thesis 4.4.2: radial lines from the hole through the plate's corners, the first
//                    ring `spacing` deep, element depths growing geometrically outwards, extruded
//                    through the thickness
//   perforated_plate one plate_with_hole tile per pitch x pitch cell of the pattern; on a square tile the
//                    radial lines are mirror-symmetric, so neighbouring tiles meet node on node and
//                    the coincident nodes are merged (the one generator that searches, by cells of a
//                    millionth of the pitch)
#include "hvi/deck/model.hpp"
#include "hvi/geometry/hex_mesh.hpp"

namespace hvi::geometry {

// revolved: smallest radius of a section, as a fraction of min(spacing, largest profile radius).
// Where the profile comes closer to the axis the mesh is that much fatter; the volume this adds is
// below pi (fraction x spacing)^2 x the axial length concerned.
inline constexpr double kRevolvedMinRadiusFraction = 0.25;

// box: throws InputError at box.where for a grading ratio outside [1, deck::kMaxBoxGradingRatio]
// and a grading centre outside the box or less than `spacing` from a face it is not on.
HexMesh mesh_box(const deck::Shape& box, double spacing);
HexMesh mesh_cylinder(const deck::Shape& cylinder, double spacing);  // a tube when inner_radius > 0
HexMesh mesh_sphere(const deck::Shape& sphere, double spacing);
HexMesh mesh_revolved(const deck::Shape& revolved, double spacing);
HexMesh mesh_plate_with_hole(const deck::Shape& plate, double spacing);
HexMesh mesh_perforated_plate(const deck::Shape& plate, double spacing);

// The mesh of an FE body: its shape meshed with body.spacing, or the shape's mesh file read
// (hex_mesh_import.hpp). Throws InputError at body.where for a spacing that is not positive and for
// meshes with a non-positive corner Jacobian.
HexMesh generate_hex_mesh(const deck::Body& body);

}  // namespace hvi::geometry
