# motion_io: the platform file I/O around the pure core: reading regular files only, atomic
# writes that leave special files, links and owners alone, recovery-copy locks. POSIX.
add_library(motion_io STATIC file_io.cpp file_lock.cpp scene_file.cpp image_file.cpp)
add_library(motionpath::io ALIAS motion_io)
motionpath_include_root(motion_io io)
target_link_libraries(motion_io PUBLIC motion_core PRIVATE motionpath_warnings)
