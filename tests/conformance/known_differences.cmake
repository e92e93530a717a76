# Cases where Candela is known to differ from Mesa and the fix has not landed
# yet. Each still runs; WILL_FAIL means CTest expects the comparison to fail,
# so the day the difference is fixed the case reports a failure and must be
# taken off this list. Every entry names its cause; none hides a regression
# elsewhere (the case's other checks are separate tests).

# Texture minification blending two mipmap levels (GL_*_MIPMAP_LINEAR) on
# a perspective floor: the level fraction differs slightly from llvmpipe's
# (at most 10/255 between adjacent levels of very different colours,
# smooth over the whole floor; the level choice itself matches, as the
# *_MIPMAP_NEAREST cases of the same program pass). llvmpipe computes the
# LOD per quad with its own approximations of rho and log2; Candela's
# pipeline follows the spec's formula.
set_tests_properties(conformance.texture_filters.96x72.nearest_mipmap_linear
                     conformance.texture_filters.96x72.linear_mipmap_linear
                     PROPERTIES WILL_FAIL TRUE)
