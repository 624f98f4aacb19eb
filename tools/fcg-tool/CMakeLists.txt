# fcg-tool uses only the public C API, as any user program would (and LCM with
# the generated fcgmsg bindings for `fcg-tool request`, which decodes replies
# with lcmtypes/decode's bounds-checked decoder).
add_executable(fcg-tool main.cpp faces_command.cpp grasp_command.cpp grasp_report.cpp load_args.cpp plan_args.cpp request_command.cpp search_progress.cpp
                        check_command.cpp json_reader.cpp json_writer.cpp number_text.cpp object_source.cpp face_info.cpp
                        output_file.cpp svg_view.cpp svg_writer.cpp utf8.cpp xml_text.cpp)
target_link_libraries(fcg-tool PRIVATE fcg fcg_shapes fcgmsg fcgmsg_decode)
