// Includes the one header a layering case names (tests/layering/CMakeLists.txt).
#include DELTALAB_LAYERING_HEADER
