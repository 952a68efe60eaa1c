# msgs: the bus message types. Fixed-size, trivially copyable, stamped and sequenced.
add_library(picopilot_msgs INTERFACE)
target_link_libraries(picopilot_msgs INTERFACE picopilot_core)
