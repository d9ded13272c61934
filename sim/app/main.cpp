// maniac: one command for the machine, its assembly language and the 1953
// methods (sim/app/app.cpp: the command line, built with the commands).
namespace maniac {
int run_command_line(int argc, char** argv);
}

int main(int argc, char** argv) { return maniac::run_command_line(argc, argv); }
