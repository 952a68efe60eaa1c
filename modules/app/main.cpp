// picopilot's entry point: everything happens in the registered subcommands (cli.hpp).
#include "app/cli.hpp"

int main(int argc, char** argv) { return pp::app::run_cli(argc, argv); }
