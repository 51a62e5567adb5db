# railcar_util: the lowest library (core/util/file_text.hpp: the one bounded
# reader of every file railcar reads, the one exclusive creator of the files it
# writes; core/util/exact_number.hpp: the one text of exact numbers;
# core/util/child_process.hpp: the one spawner of child processes, without a
# shell; core/util/stop_signals.hpp and exit_codes.hpp: how the process stops
# and what status it gives). Position independent and with hidden symbols: the
# plugins link it statically, and export nothing more than their two aliases.
add_library(railcar_util STATIC exact_number.cpp file_text.cpp shown_text.cpp child_process.cpp stop_signals.cpp
            private_cache.cpp)
target_link_libraries(railcar_util PUBLIC nlohmann_json::nlohmann_json)  # exact_number's JSON form (header only)
target_include_directories(railcar_util PUBLIC ${PROJECT_SOURCE_DIR})
set_target_properties(railcar_util PROPERTIES POSITION_INDEPENDENT_CODE ON CXX_VISIBILITY_PRESET hidden
                                              VISIBILITY_INLINES_HIDDEN ON)
