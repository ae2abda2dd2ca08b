// mesh_loader.h: read a triangle mesh file (OBJ with its MTL, PLY, OFF, STL)
// into a Scene, every triangle kept in the file's order or an ls::Error that
// says what was lost (mesh_loader.cpp; the census of each format in
// mesh_census.h).
#ifndef LINESPACE_MESH_LOADER_H
#define LINESPACE_MESH_LOADER_H

#include <string>

#include "common/scene.h"

namespace ls {

// Load only the triangles (and per-triangle colours) of a mesh file into `scene`.
// Triangles without a colour of their own (OBJ material Kd, PLY/OFF face colour)
// get `default_albedo`; the two-argument form uses kDefaultAlbedo.
// Scene.positions holds only the vertices that some triangle uses.
void load_mesh(const std::string& path, Scene& scene);
void load_mesh(const std::string& path, Scene& scene, ls_vec3f default_albedo);
inline constexpr ls_vec3f kDefaultAlbedo{0.8f, 0.8f, 0.8f};

// True when the path has a mesh file extension (.obj .ply .off .stl, any case).
bool is_mesh_path(const std::string& path);

}  // namespace ls

#endif
