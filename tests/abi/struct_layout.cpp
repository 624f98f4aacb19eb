// struct_layout.c compiled as C++: both languages must see one layout.
#include "struct_layout.c"
