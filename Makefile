# HIP: the two commands of the README, and the pieces they are made of.
# Every target sets up what it needs first (tools/setup.sh is idempotent).
.PHONY: setup build test lint format demo install clean bench-sim pictures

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

# husky_sim: sensors against pybullet, realtime factor -> bench/results/sim.json
bench-sim: setup
	tools/run.sh python bench/bench_sim.py

# Top-down map and camera frames of the shipped worlds -> docs/images/
pictures: setup
	tools/run.sh python -m husky_sim.pictures catkin_ws/src/hip_bringup/worlds/in_distribution.yaml \
	  --layout-seed 0 --x 4.5 --y 3.0 --yaw 0.6 --out docs/images
	tools/run.sh python -m husky_sim.pictures catkin_ws/src/hip_bringup/worlds/out_of_distribution.yaml \
	  --layout-seed 0 --x -3.0 --y -1.5 --yaw 0.5 --out docs/images
