#pragma once
// The contact laws, one line each: BRASH_CONTACT_LAWS(X, SEP) expands X(Type, kind) for every law,
// separated by SEP. It makes LawKind, the ContactLaw variant, the registry's table and the SIMD
// entry points of the batched kernel (contact_law_registry.h, contact_batch.h). A new law: its
// header in laws/ (the struct, with its keyword, parameters, normal response and its inverse
// (elastic_overlap, for the crushing cap), impact overlap,
// contact time, restitution force and tangential damping scale), its line here and its include
// below.
#define BRASH_CONTACT_LAWS(X, SEP)                         \
  X(HertzMindlinLaw, hertz) SEP X(LinearSpringLaw, linear) \
  SEP X(ConeLaw, cone)

#define BRASH_LAW_COMMA ,
#define BRASH_LAW_KIND_ENTRY(Type, kind) kind

namespace brash::dem {
enum class LawKind { BRASH_CONTACT_LAWS(BRASH_LAW_KIND_ENTRY, BRASH_LAW_COMMA) };
}  // namespace brash::dem
