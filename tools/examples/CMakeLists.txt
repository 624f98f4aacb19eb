# The README's C client of fcgd: LCM and the generated fcgmsg types only.
add_executable(fcg-example-grasp-client grasp_client.c)
target_link_libraries(fcg-example-grasp-client PRIVATE fcgmsg)
