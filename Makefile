# my_gurdy_description: the two commands are `make demo` and `make test`.
SHELL := /bin/bash
ROOT := $(CURDIR)
ENV := source $(ROOT)/env.sh &&
ARGS ?=

.PHONY: setup test lint unit rostest demo urdf check-urdf graph meshes bench tuning soak screenshot train clean

setup:
	@bash setup/setup.sh

## test: ruff, unit tests (pytest, no roscore), then every rostest; non-zero on any failure
test: setup
	@$(ENV) bash test/run_all.sh

## lint: ruff (ruff.toml) over the tree
lint: setup
	@$(ENV) ruff check .

unit: setup
	@$(ENV) python3 -m pytest -q -n "$${UNIT_JOBS:-2}" test/unit

rostest: setup
	@$(ENV) bash test/run_rostests.sh

## demo: the main job
demo: setup
	@$(ENV) python3 -m my_gurdy_description.tools.demo $(ARGS)

## urdf: regenerate urdf/gurdy.urdf from urdf/gurdy.urdf.xacro (fails clearly on a broken xacro)
urdf: setup
	@$(ENV) python3 -m my_gurdy_description.description.generate urdf/gurdy.urdf.xacro urdf/gurdy.urdf

check-urdf: setup
	@$(ENV) python3 -m my_gurdy_description.description.generate --check urdf/gurdy.urdf

## graph: the link/joint tree as build/graph/gurdy.pdf
graph: setup
	@$(ENV) python3 -m my_gurdy_description.tools.graph urdf/gurdy.urdf build/graph

meshes: setup
	@$(ENV) python3 -m my_gurdy_description.tools.meshes models/gurdy/meshes

## bench: the simulator's speed goals, the demo GIF's rendering time, then the behaviour benchmarks without ROS
## (LOCOMOTION_ARGS, e.g. --quick), then through ROS in fast mode and at real time, side by side
## (BEHAVIOUR_ARGS, e.g. --quick or --modes fast; the real-time half takes ~25 min), then the
## browser view's frame rate and latency in headless Chromium (WEB_ARGS, e.g. --gpu), then the gymnasium
## environment's throughput: one env against the loop, AsyncVectorEnv and Ray workers (RL_ARGS, e.g. --quick),
## then each committed walking policy (config/policy/*.npz) against its goals: in the environment
## (EVAL_ARGS) and through ROS in fast mode and at real time (EVAL_ROS_ARGS: fewer episodes, the
## real-time ones at 20 s wall each)
EVAL_ARGS ?= --episodes 100 --workers 2
EVAL_ROS_ARGS ?=
bench: setup
	@$(ENV) python3 -m my_gurdy_description.bench.speed $(ARGS)
	@$(ENV) { test -f build/artifacts/demo.bag || python3 -m my_gurdy_description.tools.demo --no-pictures >/dev/null; } && python3 -m my_gurdy_description.bench.render
	@$(ENV) python3 -m my_gurdy_description.bench.locomotion $(LOCOMOTION_ARGS)
	@$(ENV) python3 -m my_gurdy_description.bench.behaviours $(BEHAVIOUR_ARGS)
	@$(ENV) python3 -m my_gurdy_description.bench.web $(WEB_ARGS)
	@$(ENV) python3 -m my_gurdy_description.bench.rl $(RL_ARGS)
	@$(ENV) for policy in config/policy/*.npz; do \
	  python3 -m my_gurdy_description.rl.evaluate --policy $$policy $(EVAL_ARGS) && \
	  python3 -m my_gurdy_description.bench.policy_ros --policy $$policy --mode fast $(EVAL_ROS_ARGS) && \
	  python3 -m my_gurdy_description.bench.policy_ros --policy $$policy --mode real $(EVAL_ROS_ARGS) || exit 1; done

## tuning: measure what config/sim.yaml and config/gait/walk.yaml are tuned for, rewrite docs/tuning.md
tuning: setup
	@$(ENV) python3 -m my_gurdy_description.bench.tuning $(ARGS)

## soak: the reliability run on a private master (bad input, spawn/delete x 1000, 1 h sim standing and
## hopping, a 10 kHz command flood, kill -9 of each node), a table of checks; ARGS="--quick" is the
## short version make test runs (~40 s)
soak: setup
	@$(ENV) python3 -m my_gurdy_description.bench.soak $(ARGS)

## train: the default recipe: a linear walking policy for GurdyWalk-v0 by CMA-ES on 2 Ray workers (~25 min; ARGS="--variant yaw_joints" ~40 min)
## -> build/artifacts/rl/gurdy_walk_base.npz and its learning curve (ARGS, e.g. --variant yaw_joints
## --resume --address auto --method ars)
train: setup
	@$(ENV) python3 -m my_gurdy_description.rl.train $(ARGS)

clean:
	rm -rf build

## screenshot: rviz on the model under Xvfb -> build/artifacts/urdf_visualize.png
screenshot: setup
	@$(ENV) python3 -m my_gurdy_description.tools.urdf_visualize
