// The generated binding declarations (shader/pass_bindings.h): numbers from 2 in list order,
// images declared with their format and access, buffers as the macros their .glsl files use;
// and each frame pass's generated source carries the list it declares.
#include "shader/pass_bindings.h"

#include <gtest/gtest.h>

#include "core/aovs.h"
#include "shader/codegen.h"

namespace fracaleido::shader {
namespace {

TEST(PassBindings, DeclaresImagesAndBufferMacrosInListOrderFromBindingTwo) {
  const PassBindings bindings{imageBinding("inputImage", TexelFormat::Rgba32f, ImageAccess::Read, "what it holds"),
                              bufferBinding("HIT_LIST"),
                              imageBinding("outputImage", TexelFormat::Rgba16f, ImageAccess::Write),
                              imageBinding("both", TexelFormat::Rgba32f, ImageAccess::ReadWrite)};
  EXPECT_EQ(bindingDeclarations(bindings),
            "// what it holds\n"
            "layout(set = 0, binding = 2, rgba32f) uniform readonly image2D inputImage;\n"
            "#define FRAC_HIT_LIST_BINDING 3\n"
            "layout(set = 0, binding = 4, rgba16f) uniform writeonly image2D outputImage;\n"
            "layout(set = 0, binding = 5, rgba32f) uniform image2D both;\n");
}

TEST(PassBindings, EachFramePassSourceCarriesAndDeclaresItsList) {
  const fractal::OperatorStack stack;
  const MarchShaderChoices inParts{.raysPerInvocation = 8, .part = MarchPart::First};
  for (const ShaderSource& source :
       {generateMarchShader(stack), generateMarchShader(stack, inParts), generateMarchConeShader(stack),
        generateSurfaceShader(stack), generateShadeShader(true), generateShadeShader(false), generateHbaoShader(),
        generateAoBlurShader()}) {
    ASSERT_FALSE(source.bindings.empty()) << source.name;
    EXPECT_NE(source.text.find(bindingDeclarations(source.bindings)), std::string::npos) << source.name;
  }
  const auto has = [](const PassBindings& bindings, std::string_view name) {
    return std::ranges::any_of(bindings, [&](const PassBinding& b) { return b.name == name; });
  };
  EXPECT_TRUE(has(generateMarchShader(stack, inParts).bindings, "continuation"));
  EXPECT_FALSE(has(generateMarchShader(stack).bindings, "continuation"));
  // The shade pass binds every AOV image of the table, by its name, only with AOV outputs.
  const PassBindings withAovs = generateShadeShader(true).bindings, colourOnly = generateShadeShader(false).bindings;
  EXPECT_EQ(withAovs.size(), colourOnly.size() + kAovImages);
  for (std::string_view name : kAovImageNames) {
    EXPECT_TRUE(has(withAovs, name)) << name;
    EXPECT_FALSE(has(colourOnly, name)) << name;
  }
}

}  // namespace
}  // namespace fracaleido::shader
