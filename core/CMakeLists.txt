# core: see core/src
