# Small reference renders of the shipped timelines (images/, made by tools/reference-images),
# compared channel by channel with stated tolerances: a change that moves every picture the
# same way, which tests comparing two variants of one render cannot see, is caught here.
fracaleido_test(reference_tests SOURCES reference_images_test.cpp LIBS OpenImageIO::OpenImageIO LABEL gpu)
add_dependencies(reference_tests fracaleido)
