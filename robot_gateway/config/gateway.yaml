# vpf gateway configuration: the robot PC beside a KUKA KR C4/C5 with RSI.
# Every key is optional; shown here with its default. Unknown keys are an error.
rsi:
  listen_address: 0.0.0.0     # the robot PC's address on the RSI network (numeric IPv4)
  port: 49152                 # = <PORT> in RSI_EthernetConfig.xml (robot_gateway/kuka/)
  sen_type: ImFree            # = <SENTYPE>: the Type attribute of our <Sen> reply
  cycle_ms: 4                 # 4 with RSI_ON(#RELATIVE, #IPO_FAST); 12 with #IPO
  realtime_priority: 0        # e.g. 80: SCHED_FIFO for the cycle thread (needs CAP_SYS_NICE)
  cpu: -1                     # pin the cycle thread to a CPU (isolate it with isolcpus=)
  busy_poll_us: 0             # e.g. 1000: spin +-1 ms around the due time of the next <Rob>
  controller_timeout_s: 1.0

limits:                       # enforced in one place: robot_gateway/rsi/motion_limiter.h
  max_speed_m_s: 0.25         # at most 2.0 (the paper's LIN speed)
  max_accel_m_s2: 2.0
  watchdog_s: 0.5             # no action for this long: the TCP brakes to rest (> one step's travel)
  workspace_mm:               # robot base frame, what RIst reports
    x: [-1000, 1000]
    y: [-1000, 1000]
    z: [0, 2000]
  max_turn_deg_s: 90          # the tool's turn about z (A) when env.heading turns it
  max_turn_accel_deg_s2: 720
  a_range_deg: [-360, 360]    # A as commanded, continuous from where it starts (the controller limits A6 too)

camera:
  source: none                # none | /dev/video0 | 0 | image.png | video.mp4 | dds (vpf/camera_frame)
  fps: 30
  yaw_offset_deg: 0           # image "up" relative to the tool's A angle
  footprint_mm: 96            # side of the square the camera sees on the bench: measure it
  frame_timeout_s: 1.0        # no new frame this long: brake and end the episode

env:                          # the robot as a twin of `vpf sim --mode env`
  env_id: 0
  motion: settle              # settle: each step waits until the arm is at its goal (the paper's robot)
                              # stream: a step every control_step_s, the arm never stops (docs/gateway.md)
  control_step_s: 0.032       # stream only: vpf sim's control step
  step_timeout_s: 2.0
  settle_speed_m_s: 0.002
  settle_distance_m: 0.0005
  max_steps: 0                # 0: as vpf sim (3 x path length / 15 mm); 1000 without a path
  path: ""                    # train | test | FILE.csv: rewards (Eq. 9) and distances (Eq. 10)
  workbench_origin_mm: [0, 0] # workbench (0, 0) in the robot base frame; axes parallel
  off_track_m: 0.1
  heading: fixed              # fixed | follow | action, as vpf sim --heading (follow: the default policies')
  max_turn_per_step_deg: 7.3339  # vpf sim's 4 rad/s x 32 ms
  settle_turn_deg: 0.1
  robot: kr6r900              # advertised on vpf/env_info
  move_to_start: true         # with a path: a reset first drives the TCP to its start, as vpf sim
  approach_timeout_s: 60

# motor_power:
#   axis_torque_nm_per_a: [k1, k2, k3, k4, k5, k6]   # k_t x gear ratio; enables axis power

state_every_cycles: 1         # vpf/robot_state every N RSI cycles
