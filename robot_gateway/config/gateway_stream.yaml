# vpf gateway, streaming: the KR 6 cell of gateway.yaml with one action per 32 ms control
# step while the arm moves (env.motion: stream), at the limits of robot_gateway/rsi/kr6_cell.h's
# kKr6RsiStream row, which `vpf sim --realism kr6-rsi-stream` simulates. Keys not given here
# take gateway.yaml's defaults (docs/gateway.md). Faster and harder for a policy than settle:
# train it in kr6-rsi-stream before you deploy it here.
rsi:
  port: 49152
  cycle_ms: 4
  realtime_priority: 0        # e.g. 80 on the robot PC: streaming needs every cycle on time
limits:
  max_speed_m_s: 0.5          # above a policy's 15 mm per 32 ms (0.47 m/s)
  max_accel_m_s2: 4.0
  watchdog_s: 0.5
  workspace_mm:               # robot base frame: measure your cell's
    x: [-1000, 1000]
    y: [-1000, 1000]
    z: [0, 2000]
  max_turn_deg_s: 240         # a 7.3 deg turn per 32 ms step (env.heading: follow)
  max_turn_accel_deg_s2: 2400
camera:
  source: none                # /dev/video0 | dds | FILE: the camera on the tool
  footprint_mm: 96
env:
  motion: stream
  control_step_s: 0.032       # vpf sim's control step
  step_timeout_s: 2.0
  heading: fixed              # follow: the default policies'
