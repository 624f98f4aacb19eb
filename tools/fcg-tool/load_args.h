// How fcg-tool builds its object from a mesh: the fcg_load_options that
// grasp, faces and check take on the command line (--coplanar-angle, ...),
// and that grasp --json records under "load" so that check can load the
// mesh the way it was planned on.
#pragma once

#include <functional>
#include <string>

#include <fcg/fcg.h>

namespace fcg::tool {

struct LoadArgs {
    fcg_load_options options;
    unsigned given_fields = 0;  // which fields the command line gave
    LoadArgs();
};

// `into` with the fields the command line gave taken from `cli`: a
// document's recorded options, overridden one by one.
void apply_given(const LoadArgs &cli, fcg_load_options &into);

// Takes one load option (`flag`, its argument fetched with value()).
// Returns 1 when it took it, 0 when `flag` is not a load option, -1 on an
// error it printed (naming the command `cmd`).
int parse_load_option(const char *cmd, const std::string &flag, const std::function<bool(std::string &)> &value,
                      LoadArgs &out);

// The options' lines of a command's --help.
extern const char *const kLoadOptionsHelp;

// A grasp document's "load" object (as grasp --json writes it) read into
// `out`; false with the reason in `error` when it is malformed.
struct JsonValue;
bool read_load_object(const JsonValue &load, fcg_load_options &out, std::string &error);

class JsonWriter;
void write_load_object(JsonWriter &j, const fcg_load_options &o);

}  // namespace fcg::tool
