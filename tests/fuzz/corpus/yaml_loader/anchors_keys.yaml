k: &k name
*k : 1
