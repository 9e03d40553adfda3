rsi:
  listen_address: 127.0.0.1
  port: 49700
camera:
  source: dds                 # frames from vpf/camera_frame: here the camera twin
env:
  path: bend.csv
  workbench_origin_mm: [500, 0]
  heading: follow
  step_timeout_s: 5
