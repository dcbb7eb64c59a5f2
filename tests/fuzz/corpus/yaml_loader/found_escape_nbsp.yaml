k0:
 k1:
  k2:
   k3:
    k4:
     k5:
      k6:
       k7:
        k8:
         k9:
          k10:
  "        k11:
            k12:
             k13:
              k14:
               k15:
                k16:
                 >17:
              ! defaults: &model
  p;lugin: 
p  dyoungs\_modulUs: 1.04e
world: {model: {<<: *model, young__________________________________s_modulus: 1.2e4}}
 k30:
                               k31:
                           X     k32:
                                 k k34:
                                   k35:
                             # nothi       k36:
                                     k37:
                                      k38:
                                                        k53:
                                                      k54:
       
                                              