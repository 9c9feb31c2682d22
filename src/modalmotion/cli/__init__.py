"""The ``modalmotion`` command line: argparse and rich; the only layer that prints."""
