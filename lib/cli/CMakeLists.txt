# One source file per subcommand, each listed once in main.cpp's command table.
add_executable(radiance-io
  main.cpp
  json_writer.cpp
  cmd_info.cpp
  cmd_decode.cpp
  cmd_encode.cpp
)
target_link_libraries(radiance-io PRIVATE radiance_picture)
radiance_warnings(radiance-io)
install(TARGETS radiance-io RUNTIME DESTINATION bin)
