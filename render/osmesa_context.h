// A current OSMesa GL context: the software GL that lets MuJoCo render without
// a display.
#pragma once

#include <vector>

struct osmesa_context;  // GL/osmesa.h's OSMesaContext points to it

namespace rfpt::render {

// Creates an OSMesa context and makes it current on the calling thread. MuJoCo
// draws into its own offscreen framebuffer, so the context's window buffer
// stays tiny. Must exist before mjr_makeContext and outlive every mjrContext
// made in it.
class OsmesaContext {
 public:
  OsmesaContext();  // throws RenderError("cannot create OSMesa context ...")
  ~OsmesaContext();
  OsmesaContext(const OsmesaContext&) = delete;
  OsmesaContext& operator=(const OsmesaContext&) = delete;

 private:
  osmesa_context* context_ = nullptr;
  std::vector<unsigned char> window_;
};

}  // namespace rfpt::render
