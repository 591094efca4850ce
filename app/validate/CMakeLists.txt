# app/validate: the cases of `ffsim validate`. An OBJECT library so every self-registering case is linked.
add_library(ffsim_validate OBJECT registry.cpp astro_book_cases.cpp astro_reid_cases.cpp astro_reid_drag_case.cpp astro_near_circular_case.cpp
                           ch10_maintenance.cpp)
ffsim_target_defaults(ffsim_validate)
target_link_libraries(ffsim_validate PUBLIC ffsim_astro ffsim_control)
