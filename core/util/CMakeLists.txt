# railcar_util: the lowest library (core/util/file_text.hpp: the one bounded
# reader of every file railcar reads, the one exclusive creator of the files it
# writes). Position independent and with hidden symbols: the plugins link it
# statically, and export nothing more than their two aliases.
add_library(railcar_util STATIC file_text.cpp shown_text.cpp)
target_include_directories(railcar_util PUBLIC ${PROJECT_SOURCE_DIR})
set_target_properties(railcar_util PROPERTIES POSITION_INDEPENDENT_CODE ON CXX_VISIBILITY_PRESET hidden
                                              VISIBILITY_INLINES_HIDDEN ON)
