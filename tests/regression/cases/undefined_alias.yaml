name: *missing
