# motion_core: curves, arc length, timing, motion, scene document + JSON. std + GLM only
# (nlohmann-json is used privately by the scene reader/writer and does not leak into headers).
file(GLOB motion_core_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(motion_core STATIC ${motion_core_sources})
add_library(motionpath::core ALIAS motion_core)
motionpath_include_root(motion_core core)
find_package(Threads REQUIRED) # sample_csv.cpp formats rows on worker threads
target_link_libraries(motion_core PUBLIC glm::glm Threads::Threads PRIVATE nlohmann_json::nlohmann_json motionpath_warnings)
