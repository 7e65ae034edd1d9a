"""Command line of the learner: `python -m hip_learner {collect,train,library,export} --help`."""

from hip_learner.cli import main

if __name__ == "__main__":
    main()
