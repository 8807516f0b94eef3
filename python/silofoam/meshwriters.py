# SPDX-License-Identifier: GPL-3.0-or-later
"""The mesh dictionaries of a SiloGeometry: blockMeshDict, the conical
hopper's gmsh input or structured msh and extrudeMeshDict, setFieldsDict,
and the utilities that mesh a case (silofoam.silomesh writes them)."""

import math

from .conemesh import cone_grid, hopper_msh as cone_msh
from .silogeometry import WEDGE_ANGLE

__all__ = ["block_mesh_dict", "hopper_geo", "hopper_msh", "extrude_mesh_dict",
           "mesh_files", "mesh_commands", "set_fields_dict"]

HEADER = """/*--------------------------------*- C++ -*----------------------------------*\\
  siloFoam: written by silofoam.silomesh from system/siloDict; do not edit
\\*---------------------------------------------------------------------------*/
FoamFile
{
    version     2.0;
    format      ascii;
    class       dictionary;
    object      %s;
}
// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

"""


#: The conical hopper's half-section for gmsh (silomesh fills it in)
HOPPER_GEO = """// siloFoam: written by silofoam.silomesh from system/siloDict; do not edit
// Conical hopper, half-angle %(angle)g degrees: the (r, y) half-section
// (x = r), lengths in d.  extrudeMesh rotates its front into the wedge.
// Surface 1, the lip block: a structured (transfinite) trapezoid from the
// orifice up to where the cone's radius has doubled, its cells growing
// with the radius.  Surface 2, the rest: quadrilaterals sized by the
// field below.
Point(1) = {0, 0, 0};
Point(2) = {%(Ro).12g, 0, 0};
Point(3) = {%(R).12g, %(cone).12g, 0};
Point(4) = {%(R).12g, %(H).12g, 0};
Point(5) = {0, %(H).12g, 0};
Point(6) = {%(rLip).12g, %(hLip).12g, 0};
Point(7) = {0, %(hLip).12g, 0};
Line(1) = {1, 2};   // outlet
Line(2) = {2, 6};   // cone, lip block
Line(3) = {6, 3};   // cone
Line(4) = {3, 4};   // side wall
Line(5) = {4, 5};   // atmosphere
Line(6) = {5, 7};   // axis
Line(7) = {7, 1};   // axis, lip block
Line(8) = {6, 7};   // top of the lip block
Curve Loop(1) = {1, 2, 8, 7};
Plane Surface(1) = {1};
Curve Loop(2) = {-8, 3, 4, 5, 6};
Plane Surface(2) = {2};
// the orifice radius in a whole number of cells (its edge on a face)
Transfinite Curve{1, 8} = %(nO)d;
Transfinite Curve{2} = %(nLip)d Using Progression %(qLip).12g;
Transfinite Curve{7} = %(nLip)d Using Progression %(qLipInv).12g;
Transfinite Surface{1};
// dx_o within the refinement margin of the orifice, growing linearly
// to the bulk size
Field[1] = Distance;
Field[1].CurvesList = {1};
Field[2] = Threshold;
Field[2].InField = 1;
Field[2].SizeMin = %(lcO).12g;
Field[2].SizeMax = %(lc).12g;
Field[2].DistMin = %(dmin).12g;
Field[2].DistMax = %(dmax).12g;
Background Field = 2;
Mesh.MeshSizeExtendFromBoundary = 0;
Mesh.MeshSizeFromPoints = 0;
Mesh.MeshSizeFromCurvature = 0;
Mesh.RecombinationAlgorithm = 1;
Recombine Surface {1, 2};
ext[] = Extrude {0, 0, 1} { Surface{1, 2}; Layers{1}; Recombine; };
// ext[]: surface 1's top, volume, sides (curves 1, 2, 8, 7), then
// surface 2's top, volume, sides (curves -8, 3, 4, 5, 6)
Physical Surface("front") = {1, 2};
Physical Surface("back") = {ext[0], ext[6]};
Physical Surface("outlet") = {ext[2]};
Physical Surface("walls") = {ext[3], ext[9], ext[10]};
Physical Surface("atmosphere") = {ext[11]};
Physical Surface("axis") = {ext[5], ext[12]};
Physical Volume("section") = {ext[1], ext[7]};
"""

#: extrudeMesh: the gmsh section's front patch rotated by +-angle/2 about
#: the y axis (one layer: the wedge symmetric about z = 0, as blockMesh's)
EXTRUDE_WEDGE = """constructFrom   patch;
sourceCase      "$FOAM_CASE";
sourcePatches   (front);
exposedPatchName back;
flipNormals     false;
extrudeModel    wedge;
nLayers         1;
expansionRatio  1;
sectorCoeffs
{
    point       (0 0 0);
    axis        (0 1 0);
    angle       %g;
}
mergeFaces      false;
// collapse the edges on the axis: the cells there become prisms
mergeTol        1e-6;
"""


def block_mesh_dict(geo):
    xs = [s[0] for s in geo.xsegs] + [geo.W]
    ys = [s[0] for s in geo.ysegs] + [geo.H]
    nvx, nvy = len(xs), len(ys)    # vertex columns and rows
    verts, index = geo.vertices(xs, ys)

    def v(i, j, k):
        return index[i, j, k]

    # front and back: one empty patch (planar) or two wedges
    front, back = (("front", "back") if geo.axisymmetric
                   else ("frontAndBack", "frontAndBack"))
    blocks, patches = [], {}
    for i, (xa, xb, ncx, ex) in enumerate(geo.xsegs):
        for j, (_, _, ncy, ey) in enumerate(geo.ysegs):
            blocks.append(
                "    hex (%d %d %d %d %d %d %d %d) (%d %d 1) "
                "simpleGrading (%.12g %.12g 1)"
                % (v(i, j, 0), v(i + 1, j, 0), v(i + 1, j + 1, 0),
                   v(i, j + 1, 0), v(i, j, 1), v(i + 1, j, 1),
                   v(i + 1, j + 1, 1), v(i, j + 1, 1), ncx, ncy, ex, ey))
            patches.setdefault(front, []).append(
                "(%d %d %d %d)" % (v(i, j, 0), v(i, j + 1, 0),
                                   v(i + 1, j + 1, 0), v(i + 1, j, 0)))
            patches.setdefault(back, []).append(
                "(%d %d %d %d)" % (v(i, j, 1), v(i + 1, j, 1),
                                   v(i + 1, j + 1, 1), v(i, j + 1, 1)))
        patches.setdefault(geo.patch_of_column(xa, xb), []).append(
            "(%d %d %d %d)" % (v(i, 0, 0), v(i + 1, 0, 0),
                               v(i + 1, 0, 1), v(i, 0, 1)))
        patches.setdefault("atmosphere", []).append(
            "(%d %d %d %d)" % (v(i, nvy - 1, 0), v(i, nvy - 1, 1),
                               v(i + 1, nvy - 1, 1), v(i + 1, nvy - 1, 0)))
    n = nvx - 1
    for j in range(nvy - 1):
        if not geo.axisymmetric:       # the left wall (not the axis)
            patches.setdefault("walls", []).append(
                "(%d %d %d %d)" % (v(0, j, 0), v(0, j, 1),
                                   v(0, j + 1, 1), v(0, j + 1, 0)))
        patches.setdefault("walls", []).append(
            "(%d %d %d %d)" % (v(n, j, 0), v(n, j + 1, 0),
                               v(n, j + 1, 1), v(n, j, 1)))
    types = {"walls": "wall", "atmosphere": "patch",
             "frontAndBack": "empty", "front": "wedge", "back": "wedge"}
    out = [HEADER % "blockMeshDict", "scale 1;\n\nvertices\n(\n"]
    out.append("\n".join(verts) + "\n);\n\nblocks\n(\n")
    out.append("\n".join(blocks) + "\n);\n\nedges ();\n\nboundary\n(\n")
    order = ([o[0] for o in geo.openings] + ["walls", "atmosphere"]
             + sorted({front, back}, key=(front, back).index))
    for name in order:
        out.append("    %s\n    {\n        type %s;\n        faces\n"
                   "        (\n%s\n        );\n    }\n"
                   % (name, types.get(name, "patch"),
                      "\n".join("            " + f
                                for f in patches[name])))
    out.append(");\n\n")
    if geo.axisymmetric:
        # the collapsed faces on the axis: none is left, the patch is
        # empty
        out.append("defaultPatch\n{\n    name axis;\n    type empty;\n}"
                   "\n\n")
    out.append("mergePatchPairs ();\n")
    return "".join(out)


def hopper_geo(geo):
    """gmsh input of the conical hopper's (r, y) half-section, one
    cell thick in z (extrudeMesh turns its front into the wedge)."""
    h = geo.hopper
    Ro = geo.w / 2
    # the lip block ends where the cone radius is 2 Ro; its layers
    # grow by q with the cell width (square cells: q = 1 + dx_o/hLip)
    hLip = Ro / math.tan(math.radians(h["angle"]))
    nLip = max(1, int(round(math.log(2) /
                            math.log(1 + geo.dxOrifice / hLip))))
    q = 2 ** (1.0 / nLip)
    return HOPPER_GEO % dict(
        angle=h["angle"], R=geo.W, H=geo.H, Ro=Ro,
        cone=h["coneHeight"], lcO=geo.dxOrifice, lc=geo.dx,
        nO=int(round(Ro / geo.dxOrifice)) + 1,
        rLip=2 * Ro, hLip=hLip, nLip=nLip + 1, qLip=q, qLipInv=1 / q,
        dmin=geo.margin, dmax=geo.margin + max(geo.growth, 1e-6))


def extrude_mesh_dict(geo=None):
    return HEADER % "extrudeMeshDict" + EXTRUDE_WEDGE % WEDGE_ANGLE


def hopper_msh(geo):
    """gmsh msh2 text of the structured hopper's half-section
    (conemesh.py), one unit thick in z."""
    rows, _ = cone_grid(geo.w / 2, geo.W, geo.H, geo.hopper["angle"],
                        geo.cone_cells())
    return cone_msh(rows, "$Comments\nsiloFoam: written by "
                      "silofoam.silomesh from system/siloDict; do not "
                      "edit\n$EndComments\n")


def mesh_files(geo):
    """(name, text) of the mesh dictionaries under system/."""
    if geo.hopper is None:
        return [("blockMeshDict", block_mesh_dict(geo))]
    if geo.hopper["mesh"] == "structured":
        return [("hopper.msh", hopper_msh(geo)),
                ("extrudeMeshDict", extrude_mesh_dict(geo))]
    return [("hopper.geo", hopper_geo(geo)),
            ("extrudeMeshDict", extrude_mesh_dict(geo))]


def mesh_commands(geo):
    """(log name, command) of the utilities that mesh the case, run in
    the case folder."""
    if geo.hopper is None:
        return [("blockMesh", "blockMesh")]
    if geo.hopper["mesh"] == "structured":
        convert = [("gmshToFoam", "gmshToFoam system/hopper.msh")]
    else:
        convert = [("gmsh", "gmsh -3 system/hopper.geo -format msh2 "
                    "-o hopper.msh"),
                   ("gmshToFoam", "gmshToFoam hopper.msh")]
    return convert + [
        ("extrudeMesh", "extrudeMesh"),
        ("patchtypes", "/usr/bin/python3 -m silofoam.patchtypes . "
         "front=wedge back=wedge walls=wall axis=empty")]


def set_fields_dict(geo):
    return (HEADER % "setFieldsDict" +
            "defaultFieldValues\n(\n    volScalarFieldValue alpha.grains 0\n);"
            "\n\nregions\n(\n    boxToCell\n    {\n"
            "        box (-1 -1 %.12g) (%.12g %.12g %.12g);\n"
            "        fieldValues\n        (\n"
            "            volScalarFieldValue alpha.grains 1\n"
            "        );\n    }\n);\n"
            % (-geo.W - 1, geo.W + 1, geo.fill, geo.W + 2))
