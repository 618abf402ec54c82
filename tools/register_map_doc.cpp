/// deltalab_register_doc FILE [--check]: brings the generated tables of FILE (normally
/// docs/register-map.md) up to date with the register table (core/register_table.h), in place;
/// with --check it changes nothing and exits 1 when FILE is out of date.

#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

#include <deltalab/core/register_table.h>

int main(int argc, char** argv) {
    const std::string usage = "usage: deltalab_register_doc FILE [--check]";
    if (argc < 2 || argc > 3 || (argc == 3 && std::string(argv[2]) != "--check")) {
        std::cerr << usage << "\n";
        return 2;
    }
    const std::string path = argv[1];
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        std::cerr << "error: cannot read '" << path << "'\n";
        return 2;
    }
    std::ostringstream text;
    text << in.rdbuf();
    in.close();
    std::string error;
    const std::string updated = deltalab::core::regs::updateGeneratedTables(text.str(), &error);
    if (!error.empty()) {
        std::cerr << path << ": " << error << "\n";
        return 2;
    }
    if (argc == 3) {
        if (updated != text.str()) {
            std::cerr << path << ": the register tables are out of date; run "
                      << "deltalab_register_doc " << path << "\n";
            return 1;
        }
        return 0;
    }
    if (updated != text.str()) {
        std::ofstream out(path, std::ios::binary | std::ios::trunc);
        out << updated;
        if (!out) {
            std::cerr << "error: cannot write '" << path << "'\n";
            return 2;
        }
        std::cout << path << ": updated\n";
    }
    return 0;
}
