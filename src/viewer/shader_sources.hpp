// GLSL 3.30 core sources of the viewer's programs (docs/viewer.md, "Shaders").
// Every length is in G units (display_frame.hpp), every height in metres
// relative to the frame's z_ref, as the R32F height texture holds them.
#pragma once

#include "gl.hpp"

namespace telenano::viewer::shaders {

// The 3-D surface on the LOD grid: the vertex shader places grid vertex (i, j)
// on the scan (lod.hpp, GridChoice) and reads its height and normal from mip level
// u_lod; the fragment shader takes the colour from the texture at its own
// footprint, so detail finer than a cell still shows.
extern const gl::ProgramSource kSurfaceGrid;

// The one-triangle-pair-per-pixel baseline: positions and slopes in a vertex
// buffer, normals interpolated; coloured and lit as the grid.
extern const gl::ProgramSource kFullMesh;

// The 2-D image: a quad textured with the heights through the palette, no
// lighting (the gray-level image of the paper's Sec. 4.2).
extern const gl::ProgramSource kImage;

// Ball and cone: Blinn-Phong lit, one colour; u_alpha < 1 shows the parts
// hidden behind the surface faintly.
extern const gl::ProgramSource kMarker;

// Dotted lines: fragments in every other u_dash of the distance along the line are dropped.
extern const gl::ProgramSource kDottedLine;

}  // namespace telenano::viewer::shaders
