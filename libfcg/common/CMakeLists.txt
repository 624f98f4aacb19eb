fcg_part(common SOURCES error.cpp text.cpp)
