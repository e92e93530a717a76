#include "pipeline/pipeline.hpp"

#include "core/thread_pool.hpp"

namespace candela::pipeline {

struct Pipeline::Impl {
  explicit Impl(int threads) : pool(threads > 0 ? threads : default_thread_count()) {}
  ThreadPool pool;
};

Pipeline::Pipeline(int thread_count) : impl_(std::make_unique<Impl>(thread_count)) {}
Pipeline::~Pipeline() = default;

int Pipeline::thread_count() const {
  return impl_->pool.thread_count();
}

// The skeleton: the staged renderer (vertex ► … ► framebuffer) replaces this.
void Pipeline::draw(const DrawState&, Primitive, std::span<const VertexInput>, Framebuffer&) {}

void Pipeline::clear(const ClearRequest& request, Framebuffer& framebuffer) {
  clear_framebuffer(framebuffer, request);
}

void Pipeline::finish() {}

}  // namespace candela::pipeline
