// ray_kind_option.h: --rays, the ray kinds a command traces besides (or
// instead of) its frames (common/secondary_rays.h).
#ifndef LINESPACE_APP_RAY_KIND_OPTION_H
#define LINESPACE_APP_RAY_KIND_OPTION_H

#include <string>

#include "common/secondary_rays.h"

namespace ls {

// "primary+shadow", "ao" or "bounce" (ray_kind_name's spellings); ls::Error
// naming the accepted values otherwise.
RayKind parse_ray_kind(const std::string& name);

}  // namespace ls

#endif
