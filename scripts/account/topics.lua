-- account/topics.lua — the topics of the account's claims, in its order:
-- account/claims/TOPIC.lua holds the claims, account/rules/TOPIC.lua
-- their rules (claims.lua runs them; tests/analysis/test_claims.lua checks them).
return {"qstar", "kinetic", "bagnold", "angles", "collisions", "constitutive", "orders", "hardcore"}
