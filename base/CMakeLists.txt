add_library(capsflow_base atomic_file.cpp code_version.cpp stop_request.cpp)
target_link_libraries(capsflow_base PUBLIC capsflow_options)
add_dependencies(capsflow_base capsflow_version_header)  # code_version.cpp includes capsflow_version.hpp
