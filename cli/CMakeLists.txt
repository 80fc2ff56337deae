# The command line's own machinery, apart from the commands: usage errors with "did you
# mean", `werkbank help COMMAND`, the help examples read from data/help-examples.txt.
# Only this module and app/ see CLI11.
werkbank_module(cli PUBLIC werkbank::core CLI11::CLI11)
