name: demo
fixed: &nodes [0, *nodes]
