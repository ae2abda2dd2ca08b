// ray_kind_option.cpp: --rays (ray_kind_option.h).
#include "ray_kind_option.h"

#include "common/error.h"

namespace ls {

RayKind parse_ray_kind(const std::string& name) {
  for (RayKind k : {RayKind::primary_shadow, RayKind::ao, RayKind::bounce})
    if (name == ray_kind_name(k)) return k;
  throw Error("unknown ray kind '" + name + "' (choose primary+shadow, ao or bounce)");
}

}  // namespace ls
