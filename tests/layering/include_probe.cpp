// Compiled by the layering tests (CMakeLists.txt beside this file), never linked: includes the one
// header named by MOTIONPATH_PROBE_HEADER with a layer's include roots, to show which headers that
// layer can reach.
#include MOTIONPATH_PROBE_HEADER
