# motion_io: the platform file I/O around the pure core: reading regular files only, atomic
# writes that leave special files, links and owners alone, recovery-copy locks. POSIX.
add_library(motion_io STATIC file_io.cpp file_lock.cpp scene_file.cpp)
add_library(motionpath::io ALIAS motion_io)
target_include_directories(motion_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(motion_io PUBLIC motion_core PRIVATE motionpath_warnings)
