#include "raster/depth.hpp"

namespace candela::raster {

std::string_view depth_func_name(DepthFunc func) {
  for (const DepthFuncInfo& info : kDepthFuncs)
    if (info.func == func) return info.gl_name;
  return "invalid";
}

bool depth_test_and_write(DepthBuffer& depth, int x, int y, float incoming, DepthState state) {
  if (!depth.contains(x, y)) return false;
  float& stored = depth.at(x, y);
  if (!passes_depth_test(state.func, incoming, stored)) return false;
  if (state.write_mask) stored = incoming;
  return true;
}

}  // namespace candela::raster
