# HIP: the two commands of the README, and the pieces they are made of.
# Every target sets up what it needs first (tools/setup.sh is idempotent).
.PHONY: setup build test lint format demo install clean

setup:
	tools/setup.sh

build:
	tools/setup.sh

test:
	tools/test.sh

lint: setup
	tools/lint.sh

format: setup
	tools/lint.sh --fix

install: setup
	tools/build.sh install

demo: setup
	tools/demo.sh

clean:
	rm -rf catkin_ws/build catkin_ws/devel catkin_ws/install catkin_ws/*.log
