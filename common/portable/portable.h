// portable.h: the one vocabulary that host C++ and OpenCL C share.
//
// Every header under common/ that both backends must evaluate to the same bits
// (exact predicates, shaft indexing, DDA, ray-triangle test, shading) is written
// in the common subset of C++17 and OpenCL C 1.2 and includes only this file.
// The rules that keep the arithmetic identical on both sides:
//   * no fused multiply-add: C++ is built with -ffp-contract=off, every kernel
//     carries `#pragma OPENCL FP_CONTRACT OFF`;
//   * float division and sqrt correctly rounded: kernels are built with
//     -cl-fp32-correctly-rounded-divide-sqrt;
//   * no transcendental built-ins (exp, pow, sin, ...) in anything that must match.
#ifndef LINESPACE_PORTABLE_H
#define LINESPACE_PORTABLE_H

#ifdef __OPENCL_VERSION__
typedef long ls_i64;
typedef int ls_i32;
typedef uint ls_u32;
typedef uchar ls_u8;
// static inline: C99 inline rules would leave an external definition missing
// on compilers that decide not to inline a function.
#define LS_FN static inline
#define LS_RARE_FN static inline
#define LS_HOT_FN static inline
#define LS_GLOBAL __global
#define LS_CONST __constant
#define ls_sqrtf(x) sqrt(x)
#define ls_fabsf(x) fabs(x)
#define ls_floorf(x) floor(x)
#define ls_sqrtd(x) sqrt(x)
#define ls_isfinitef(x) isfinite(x)
#else
#include <cmath>
#include <cstdint>
typedef int64_t ls_i64;
typedef int32_t ls_i32;
typedef uint32_t ls_u32;
typedef uint8_t ls_u8;
#define LS_FN inline
// A function called rarely from a hot loop: kept out of line on the host so
// that the loop's common path stays small (the result is the same).
#define LS_RARE_FN __attribute__((noinline)) inline
// A small function called in a hot loop: always inlined on the host, where
// the compiler would otherwise keep some out of line and copy their struct
// arguments at every call (the result is the same).
#define LS_HOT_FN __attribute__((always_inline)) inline
#define LS_GLOBAL
#define LS_CONST const
inline float ls_sqrtf(float x) { return std::sqrt(x); }
inline float ls_fabsf(float x) { return std::fabs(x); }
inline float ls_floorf(float x) { return std::floor(x); }
inline double ls_sqrtd(double x) { return std::sqrt(x); }  // correctly rounded in OpenCL C too
inline int ls_isfinitef(float x) { return std::isfinite(x); }
#endif

#define LS_NO_HIT 0xFFFFFFFFu
#define LS_FLOAT_INF (1.0f / 0.0f)

// A point or vector with float components (world space or grid space).
typedef struct {
  float x, y, z;
} ls_vec3f;

// A point or vector on the integer lattice of grid space (see grid_scene.h).
typedef struct {
  ls_i64 x, y, z;
} ls_vec3l;

LS_FN ls_vec3f ls_v3f(float x, float y, float z) {
  ls_vec3f r;
  r.x = x;
  r.y = y;
  r.z = z;
  return r;
}
LS_FN ls_vec3l ls_v3l(ls_i64 x, ls_i64 y, ls_i64 z) {
  ls_vec3l r;
  r.x = x;
  r.y = y;
  r.z = z;
  return r;
}

// Float vector algebra; every operation rounds once, in this order.
LS_FN ls_vec3f ls_add(ls_vec3f a, ls_vec3f b) { return ls_v3f(a.x + b.x, a.y + b.y, a.z + b.z); }
LS_FN ls_vec3f ls_sub(ls_vec3f a, ls_vec3f b) { return ls_v3f(a.x - b.x, a.y - b.y, a.z - b.z); }
LS_FN ls_vec3f ls_scale(ls_vec3f a, float s) { return ls_v3f(a.x * s, a.y * s, a.z * s); }
LS_FN ls_vec3f ls_mul(ls_vec3f a, ls_vec3f b) { return ls_v3f(a.x * b.x, a.y * b.y, a.z * b.z); }
LS_FN float ls_dot(ls_vec3f a, ls_vec3f b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
LS_FN ls_vec3f ls_cross(ls_vec3f a, ls_vec3f b) {
  return ls_v3f(a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x);
}
LS_FN ls_vec3f ls_normalize(ls_vec3f a) {
  float len = ls_sqrtf(ls_dot(a, a));
  return len > 0.0f ? ls_scale(a, 1.0f / len) : a;
}
LS_FN float ls_comp(ls_vec3f a, int axis) { return axis == 0 ? a.x : (axis == 1 ? a.y : a.z); }

// Integer vector algebra on the lattice: exact while |components| < 2^21
// for differences and products as bounded in exact_predicates.h.
LS_FN ls_vec3l ls_subl(ls_vec3l a, ls_vec3l b) { return ls_v3l(a.x - b.x, a.y - b.y, a.z - b.z); }
LS_FN ls_i64 ls_dotl(ls_vec3l a, ls_vec3l b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
LS_FN ls_vec3l ls_crossl(ls_vec3l a, ls_vec3l b) {
  return ls_v3l(a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x);
}
LS_FN ls_i64 ls_compl(ls_vec3l a, int axis) { return axis == 0 ? a.x : (axis == 1 ? a.y : a.z); }
LS_FN int ls_is_zerol(ls_vec3l a) { return a.x == 0 && a.y == 0 && a.z == 0; }

#endif
