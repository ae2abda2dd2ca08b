// trace_arguments.h: the kernel arguments of the structure a trace kernel
// walks, described once.
//
// Every kernel of trace.cl walks an ls_structure (common/portable/trace_walk.h). Its
// fields reach the kernel as arguments, and this table is the one place that
// says which, in which order and of which type. It is an X-macro: each user
// passes one macro per kind of row and the table expands them in order:
//   SCALAR(name, field)  an int argument `name`, ls_structure's `field`
//   BUFFER(type, name)   a `__global const type*` argument `name`, the field of
//                        the same name (a device buffer on the host)
// From it follow
//   * the kernels' parameter list and the filling of their ls_structure
//     (trace.cl: LS_STRUCTURE_PARAMETERS, LS_FILL_STRUCTURE_S);
//   * the host's buffers and argument setting (gpu/opencl_tracer.h:
//     OpenClStructureBuffers; gpu/opencl_tracer.cpp: set_structure_arguments,
//     which sets each row by its name, as every kernel argument is set
//     (OpenClKernel::arg, gpu/opencl_context.h), and checks at compile time
//     that each row's type is its field's).
// So the host and the kernels cannot disagree on names or types.
//
// Adding a buffer to the structure (say a per-voxel `uint` buffer `voxelInfo`):
//   1. add the field to ls_structure (common/portable/trace_walk.h):
//        LS_GLOBAL const ls_u32* voxelInfo;
//   2. add one row here, anywhere in the table:
//        BUFFER(ls_u32, voxelInfo)
//   3. upload it in OpenClTracer's constructor (gpu/opencl_tracer.cpp):
//        buffers_.voxelInfo = ctx_->buffer_from(host_vector, "voxelInfo");
//      (a buffer left unset is passed as NULL: a structure that does not
//      read it needs nothing), and point the reference's ls_structure at the
//      host vector (common/walk_structure.h).
// A scalar is the same with SCALAR(name, field) and an ls_i32 field, which
// the host sets from the ls_structure of OpenClTracer::walk_.
//
// Every field of ls_structure has a row: a field without one would be left
// unset in the kernels.
#ifndef LINESPACE_TRACE_ARGUMENTS_H
#define LINESPACE_TRACE_ARGUMENTS_H

#define LS_TRACE_STRUCTURE(SCALAR, BUFFER)    \
  /* the grid (ls_grid) */                    \
  SCALAR(rx, g.res[0])                        \
  SCALAR(ry, g.res[1])                        \
  SCALAR(rz, g.res[2])                        \
  SCALAR(voxel_units, g.voxel_units)          \
  SCALAR(patches, g.patches)                  \
  /* what is walked, and how */               \
  SCALAR(structure, structure)                \
  SCALAR(layout, layout)                      \
  SCALAR(shafts, shafts)                      \
  SCALAR(sorted, sorted)                      \
  SCALAR(has_back, has_back)                  \
  SCALAR(method, method.method)               \
  SCALAR(method_k, method.k)                  \
  SCALAR(min_candidates, method.min_candidates) \
  SCALAR(plane, method.plane)                 \
  /* the scene and the grid's lists */        \
  BUFFER(float, triangles)                    \
  BUFFER(ls_u32, offset_VoxelCandList)        \
  BUFFER(ls_u32, voxelCandList)               \
  BUFFER(ls_u8, emptyDistance)                \
  /* the line space, thesis layout */         \
  BUFFER(ls_u32, offset_LS)                   \
  BUFFER(ls_u32, lineSpaces)                  \
  BUFFER(ls_u32, offset_LSCandList)           \
  BUFFER(ls_u32, lsCandList)                  \
  BUFFER(ls_u32, lsCandListBack)              \
  /* the line space, compact layout */        \
  BUFFER(ls_u8, lsCompact)                    \
  BUFFER(ls_u32, offset_LSBack)               \
  BUFFER(ls_u8, lsCompactBack)

#endif
