#pragma once
// The normal/tangential elastic laws of the spring–damper–slider contact (docs/design/PHYSICS.md
// §1.1), one header each in laws/ (their list: laws/law_list.h). Each law is a small value type
// with pure member functions; the contact kernel is a template over the law, so the inner loop has
// no virtual call (docs/design/ARCHITECTURE.md "Extension points").
#include "brash/dem/laws/cone.h"
#include "brash/dem/laws/hertz_mindlin.h"
#include "brash/dem/laws/law_base.h"
#include "brash/dem/laws/linear_spring.h"
