# term_random: the listing's RAILF1 shape filter as one rail profile of distance.
add_library(railcar_term_random STATIC term_random.cpp)
target_include_directories(railcar_term_random PUBLIC ${PROJECT_SOURCE_DIR}/plugins ${PROJECT_SOURCE_DIR}/include)
set_target_properties(railcar_term_random PROPERTIES POSITION_INDEPENDENT_CODE ON)
