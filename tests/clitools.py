"""Helpers shared by the CLI tests."""

from modalmotion.cli.main import main


def run(capsys, *argv):
    """Run the command line in-process; return (exit code, stdout, stderr)."""
    code = main(list(argv))
    out, err = capsys.readouterr()
    return code, out, err
