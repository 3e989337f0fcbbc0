name: café
robot: {}
