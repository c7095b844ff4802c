// A test fixture with one headless OpenGL context for the whole suite (made once: contexts are slow to create).
#pragma once

#include <gtest/gtest.h>

#include <memory>

#include "env/mujoco/egl_context.h"

namespace rummage::testing {

class EglTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { egl_ = EglContext::Create(); }
  static void TearDownTestSuite() { egl_.reset(); }
  static inline std::unique_ptr<EglContext> egl_;
};

}  // namespace rummage::testing
